<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="ego_type" vClass="passenger" length="4.5" width="1.8" accel="3.0" decel="4.5"
           emergencyDecel="9.0" maxSpeed="33.4" minGap="0.5" tau="0.3" sigma="0" speedFactor="1" speedDev="0" jmStoplineGap="0"
           color="0,160,255"/>
    <vType id="car" vClass="passenger" length="4.5" sigma="0.5" speedDev="0.1" color="200,200,200"/>
    <route id="ego_route" edges="WJ JE"/>
    <route id="north_south" edges="NJ JS"/>
    <route id="south_north" edges="SJ JN"/>
    <vehicle id="ego" type="ego_type" route="ego_route" depart="0" departSpeed="0" departPos="0"/>
    <!-- Cross traffic with gaps the ego has to wait for once it may pass the red. -->
    <flow id="cross_ns" type="car" route="north_south" begin="0" end="3600" vehsPerHour="250" departSpeed="max"/>
    <flow id="cross_sn" type="car" route="south_north" begin="0" end="3600" vehsPerHour="250" departSpeed="max"/>
</routes>
