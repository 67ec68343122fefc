<?xml version="1.0" encoding="UTF-8"?>
<!-- The malfunction: the light is stuck red for the ego's approach (link 2) and green for the
     cross streams (links 0, 1), for longer than any run lasts. -->
<tlLogics>
    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="100000" state="GGr"/>
    </tlLogic>
</tlLogics>
