<?xml version="1.0" encoding="UTF-8"?>
<!-- A straight three-lane carriageway, 2 km. -->
<nodes>
    <node id="A" x="0" y="0" type="priority"/>
    <node id="B" x="2000" y="0" type="priority"/>
</nodes>
