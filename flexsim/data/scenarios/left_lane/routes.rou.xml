<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="ego_type" vClass="passenger" length="4.5" width="1.8" accel="3.0" decel="4.5"
           emergencyDecel="9.0" maxSpeed="33.4" minGap="0.5" tau="0.3" sigma="0" speedFactor="1"
           speedDev="0" jmStoplineGap="0" color="0,160,255"/>
    <vType id="slow" vClass="passenger" length="7.0" maxSpeed="9.0" sigma="0.3" speedDev="0.05" color="140,140,140"/>
    <!-- A steady leader that keeps its lane: the one the ego follows when it may not overtake. -->
    <vType id="slow_lead" vClass="passenger" length="7.0" maxSpeed="9.0" sigma="0" speedDev="0"
           lcStrategic="0" lcSpeedGain="0" lcKeepRight="0" lcCooperative="0" color="110,110,110"/>
    <vType id="car" vClass="passenger" length="4.5" maxSpeed="22.0" sigma="0.5" speedDev="0.1" color="200,200,200"/>
    <route id="r" edges="AB"/>
    <!-- Slower traffic ahead of the ego on the two outer (slow) lanes: index 0 and 1 are the
         rightmost lanes on a right-hand network, the leftmost ones with lefthand=true. -->
    <vehicle id="slow_0" type="slow" route="r" depart="0" departLane="0" departPos="40" departSpeed="max"/>
    <vehicle id="slow_1" type="slow_lead" route="r" depart="0" departLane="1" departPos="70" departSpeed="max"/>
    <vehicle id="slow_2" type="slow" route="r" depart="0" departLane="0" departPos="160" departSpeed="max"/>
    <vehicle id="slow_3" type="slow" route="r" depart="0" departLane="1" departPos="220" departSpeed="max"/>
    <vehicle id="slow_4" type="slow" route="r" depart="0" departLane="0" departPos="330" departSpeed="max"/>
    <vehicle id="slow_5" type="slow" route="r" depart="0" departLane="1" departPos="420" departSpeed="max"/>
    <vehicle id="ego" type="ego_type" route="r" depart="0" departLane="1" departPos="0" departSpeed="0"/>
    <flow id="slow_flow" type="slow" route="r" begin="3" end="3600" vehsPerHour="400" departLane="random" departSpeed="max"/>
    <flow id="car_flow" type="car" route="r" begin="3" end="3600" vehsPerHour="300" departLane="best" departSpeed="max"/>
</routes>
