<?xml version="1.0" encoding="UTF-8"?>
<!-- The road users flexsim's real-map scenarios add to Berlin-Adlershof (background traffic uses
     SUMO's default types). -->
<routes>
    <!-- the ego: as on flexsim's own roads (sigma 0, exact speeds); lcOpposite 0 so that only the
         planner's use_opposite_lane opens the opposite lane -->
    <vType id="ego_type" vClass="passenger" length="4.5" width="1.8" accel="3.0" decel="4.5"
           emergencyDecel="9.0" maxSpeed="33.4" minGap="0.3" tau="0.3" sigma="0" speedFactor="1"
           speedDev="0" lcOpposite="0" jmStoplineGap="0" color="0,160,255"/>
    <!-- a slow car that keeps its lane (no keep-right, no speed gain): a lead to follow -->
    <vType id="slow_car" vClass="passenger" length="4.5" maxSpeed="8.0" sigma="0" speedDev="0"
           lcOpposite="0" lcKeepRight="0" lcSpeedGain="0" color="255,200,0"/>
    <vType id="car" vClass="passenger" length="4.5" sigma="0.5" speedDev="0.1" lcOpposite="0" color="200,200,200"/>
    <vType id="walker" vClass="pedestrian" maxSpeed="1.0" speedDev="0" color="255,40,40"/>
    <!-- a broken-down car blocking a lane (a static obstacle: its type id starts with "obstacle");
         a passenger-class obstacle, which SUMO's opposite-lane overtaking will pass on this
         network (it never passed the 0.5 m "ignoring"-class cone here) -->
    <vType id="obstacle_car" vClass="passenger" length="4.5" maxSpeed="1" color="255,120,0"/>
    <vType id="obstacle_cone" vClass="ignoring" length="0.5" width="0.5" minGap="0" maxSpeed="1"
           guiShape="scooter" color="255,120,0"/>
</routes>
