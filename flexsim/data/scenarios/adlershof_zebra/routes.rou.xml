<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <!-- A walker crosses Rudower Chaussee on the zebra crossing at node 1523542379 (the OSM
         crossing made a priority one by ../adlershof/zebra.con.xml) as the ego approaches. -->
    <person id="ped" type="walker" depart="4" departPos="0">
        <walk from="37958340#2" to="143308542#13" arrivalPos="5"/>
    </person>
</routes>
