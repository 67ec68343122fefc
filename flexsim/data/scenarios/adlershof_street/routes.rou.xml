<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <!-- Hermann-Dorner-Allee (135777010#5 / -135777010#5): one car lane each way beside the
         sidewalks, a dead end with a turning place. A cone blocks the ego's lane; cars that
         entered beyond it turn at the end and come back as oncoming traffic. -->
    <vehicle id="stalled" type="obstacle_car" depart="0" departPos="120" departLane="1" departSpeed="0">
        <route edges="135777010#5"/>
        <stop lane="135777010#5_1" endPos="120.5" duration="100000"/>
    </vehicle>
    <flow id="oncoming" type="car" begin="0" end="3600" vehsPerHour="120" departPos="180" departLane="1"
          departSpeed="max" from="135777010#5" to="-135777010#4"/>
</routes>
