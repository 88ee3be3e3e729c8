<?xml version="1.0" encoding="UTF-8"?>
<!-- 3 lanes one way (+x), 3.2 m wide, 15.6 m/s (35 mph); no sidewalks, no pedestrians.
     spreadType="center": the lanes are centred on y = 0, so the middle lane (index 1) runs along y = 0. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="road_0" from="start" to="mid" priority="1" numLanes="3" speed="15.6" width="3.2" spreadType="center" disallow="pedestrian"/>
    <edge id="road_1" from="mid" to="end" priority="1" numLanes="3" speed="15.6" width="3.2" spreadType="center" disallow="pedestrian"/>
</edges>
