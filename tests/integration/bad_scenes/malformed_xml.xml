<graspsim>
<body name="a" kind="fixed">
</graspsim>
