<graspsim>
  <!-- eight includes per level, seven levels: 2.4 million files to read -->
</graspsim>
