<?xml version="1.0" encoding="UTF-8"?>
<!-- Edge types of the Strip network. sidewalkWidth adds a sidewalk as lane 0 of every edge of
     that type (road lanes then start at index 1); road lanes disallow pedestrians. -->
<types xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/types_file.xsd">
    <!-- Las Vegas Blvd: 35 mph, 3 through lanes per one-way carriageway -->
    <type id="boulevard" priority="3" numLanes="3" speed="15.6" width="3.2" sidewalkWidth="3.0" disallow="pedestrian" oneway="true"/>
    <!-- cross streets: 2 lanes each way, 50 km/h -->
    <type id="cross" priority="2" numLanes="2" speed="13.9" width="3.2" sidewalkWidth="2.0" disallow="pedestrian" oneway="true"/>
    <!-- hotel driveways: one lane, walking pace of a porte-cochere, no sidewalk -->
    <type id="driveway" priority="1" numLanes="1" speed="5.6" width="3.5" disallow="pedestrian" oneway="true"/>
    <!-- turnaround bulbs at the corridor ends (lane 3 -> the other carriageway's lane 3): one lane, no sidewalk, 20 km/h -->
    <type id="turnaround" priority="1" numLanes="1" speed="5.6" width="3.2" disallow="pedestrian" oneway="true"/>
</types>
