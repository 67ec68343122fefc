<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <!-- a slow car (8 m/s) ahead of the ego on Rudower Chaussee; it stops at the stuck red -->
    <trip id="lead" type="slow_car" depart="0" departLane="2" departSpeed="max" from="46039050#0" to="143308542#0"/>
</routes>
