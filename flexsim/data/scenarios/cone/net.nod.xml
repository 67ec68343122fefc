<?xml version="1.0" encoding="UTF-8"?>
<!-- A straight two-way road, one lane each way, 600 m. -->
<nodes>
    <node id="A" x="0" y="0" type="priority"/>
    <node id="B" x="600" y="0" type="priority"/>
</nodes>
