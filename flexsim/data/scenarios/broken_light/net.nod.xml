<?xml version="1.0" encoding="UTF-8"?>
<!-- A four-arm signalised junction J. The ego comes from the west; cross traffic runs north-south. -->
<nodes>
    <node id="W" x="-250" y="0" type="priority"/>
    <node id="J" x="0" y="0" type="traffic_light" tl="J"/>
    <node id="E" x="250" y="0" type="priority"/>
    <node id="N" x="0" y="250" type="priority"/>
    <node id="S" x="0" y="-250" type="priority"/>
</nodes>
