<graspsim>
  <include file="../bad_urdf/negative_mass.urdf"/>
</graspsim>
