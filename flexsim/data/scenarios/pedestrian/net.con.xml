<?xml version="1.0" encoding="UTF-8"?>
<!-- The zebra crossing over the east arm: pedestrians have priority over vehicles. -->
<connections>
    <crossing node="J" edges="JE EJ" priority="true" width="3.0"/>
</connections>
