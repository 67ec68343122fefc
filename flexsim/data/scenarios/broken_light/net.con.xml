<?xml version="1.0" encoding="UTF-8"?>
<!-- Straight movements only: the ego's through movement and the two cross streams. -->
<connections>
    <connection from="WJ" to="JE" fromLane="0" toLane="0"/>
    <connection from="NJ" to="JS" fromLane="0" toLane="0"/>
    <connection from="SJ" to="JN" fromLane="0" toLane="0"/>
</connections>
