<?xml version="1.0" encoding="UTF-8"?>
<!-- Equal lengths so that netconvert (opposites.guess) pairs AB with BA for overtaking. -->
<edges>
    <edge id="AB" from="A" to="B" numLanes="1" speed="13.89"/>
    <edge id="BA" from="B" to="A" numLanes="1" speed="13.89"/>
</edges>
