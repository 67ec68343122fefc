<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="WJ" from="W" to="J" numLanes="1" speed="13.89"/>
    <edge id="JE" from="J" to="E" numLanes="1" speed="13.89"/>
    <edge id="NJ" from="N" to="J" numLanes="1" speed="13.89"/>
    <edge id="JS" from="J" to="S" numLanes="1" speed="13.89"/>
    <edge id="SJ" from="S" to="J" numLanes="1" speed="13.89"/>
    <edge id="JN" from="J" to="N" numLanes="1" speed="13.89"/>
</edges>
