<?xml version="1.0" encoding="UTF-8"?>
<!-- The light at Rudower Chaussee x Adlergestell's west arm (GS_cluster_1560223815_...) stuck
     in its first phase: red for the eastbound approach on 46039050#4 (links 8-11), green for
     the rest. Loaded last, this program is the one that runs. -->
<additional>
    <tlLogic id="GS_cluster_1560223815_1560223847_301292612_56231397" type="static" programID="stuck" offset="0">
        <phase duration="100000" state="GGggggggrrrrrGrGGr"/>
    </tlLogic>
</additional>
