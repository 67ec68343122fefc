<?xml version="1.0" encoding="UTF-8"?>
<!-- A straight 30 km/h street with a zebra crossing at J. -->
<nodes>
    <node id="W" x="-150" y="0" type="priority"/>
    <node id="J" x="0" y="0" type="priority"/>
    <node id="E" x="150" y="0" type="priority"/>
</nodes>
