<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <!-- lcOpposite 0: SUMO would otherwise overtake through the opposite lane by itself; only the
         planner's use_opposite_lane (after stop_duration, in a safe gap) turns it on. -->
    <vType id="ego_type" vClass="passenger" length="4.5" width="1.8" accel="3.0" decel="4.5"
           emergencyDecel="9.0" maxSpeed="33.4" minGap="0.3" tau="0.3" sigma="0" speedFactor="1"
           speedDev="0" lcOpposite="0" jmStoplineGap="0" color="0,160,255"/>
    <vType id="car" vClass="passenger" length="4.5" sigma="0.5" speedDev="0.1" lcOpposite="0" color="200,200,200"/>
    <!-- The cone: a short stationary "vehicle" (static obstacle types start with "obstacle"). -->
    <vType id="obstacle_cone" vClass="ignoring" length="0.5" width="0.5" minGap="0" maxSpeed="1"
           guiShape="scooter" color="255,120,0"/>
    <route id="ego_route" edges="AB"/>
    <route id="oncoming" edges="BA"/>
    <vehicle id="cone" type="obstacle_cone" route="ego_route" depart="0" departPos="300" departSpeed="0">
        <stop lane="AB_0" endPos="300.5" duration="100000"/>
    </vehicle>
    <vehicle id="ego" type="ego_type" route="ego_route" depart="0" departSpeed="0" departPos="0"/>
    <flow id="oncoming" type="car" route="oncoming" begin="0" end="3600" vehsPerHour="360" departSpeed="max"/>
</routes>
