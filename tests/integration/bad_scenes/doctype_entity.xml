<?xml version="1.0"?>
<!DOCTYPE graspsim [ <!ENTITY boom "boom"> ]>
<graspsim/>
