<?xml version="1.0" encoding="UTF-8"?>
<!-- One lane each way with a sidewalk (lane 0) on each side. -->
<edges>
    <edge id="WJ" from="W" to="J" numLanes="1" speed="8.33" sidewalkWidth="2.0"/>
    <edge id="JE" from="J" to="E" numLanes="1" speed="8.33" sidewalkWidth="2.0"/>
    <edge id="EJ" from="E" to="J" numLanes="1" speed="8.33" sidewalkWidth="2.0"/>
    <edge id="JW" from="J" to="W" numLanes="1" speed="8.33" sidewalkWidth="2.0"/>
</edges>
