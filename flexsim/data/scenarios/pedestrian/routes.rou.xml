<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="ego_type" vClass="passenger" length="4.5" width="1.8" accel="3.0" decel="4.5"
           emergencyDecel="9.0" maxSpeed="33.4" minGap="0.3" tau="0.3" sigma="0" speedFactor="1"
           speedDev="0" jmStoplineGap="0" color="0,160,255"/>
    <vType id="car" vClass="passenger" length="4.5" sigma="0.5" speedDev="0.1" color="200,200,200"/>
    <vType id="walker" vClass="pedestrian" maxSpeed="1.0" speedDev="0" color="255,40,40"/>
    <route id="ego_route" edges="WJ JE"/>
    <route id="westbound" edges="EJ JW"/>
    <vehicle id="ego" type="ego_type" route="ego_route" depart="0" departSpeed="0" departPos="0" departLane="1"/>
    <!-- Traffic the other way, so the crossing is a street and not a test bench. -->
    <flow id="westbound" type="car" route="westbound" begin="0" end="3600" vehsPerHour="200" departLane="1" departSpeed="max"/>
    <!-- The pedestrian crosses from the north sidewalk to the south one, through the ego's lane. -->
    <person id="ped" type="walker" depart="9" departPos="140">
        <walk from="EJ" to="JE" arrivalPos="20"/>
    </person>
</routes>
