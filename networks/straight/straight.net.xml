<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T11:21:11.929106+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="straight.nod.xml"/>
        <edge-files value="straight.edg.xml"/>
    </input>

    <output>
        <output-file value="/work/main/networks/straight/straight.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <verbose value="false"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,1000.00,0.00" origBoundary="0.00,0.00,1000.00,0.00" projParameter="!"/>

    <edge id=":mid_0" function="internal">
        <lane id=":mid_0_0" index="0" disallow="pedestrian" speed="15.60" length="0.10" width="3.20" shape="500.00,-3.20 500.00,-3.20"/>
        <lane id=":mid_0_1" index="1" disallow="pedestrian" speed="15.60" length="0.10" width="3.20" shape="500.00,0.00 500.00,0.00"/>
        <lane id=":mid_0_2" index="2" disallow="pedestrian" speed="15.60" length="0.10" width="3.20" shape="500.00,3.20 500.00,3.20"/>
    </edge>

    <edge id="road_0" from="start" to="mid" priority="1" spreadType="center">
        <lane id="road_0_0" index="0" disallow="pedestrian" speed="15.60" length="500.00" width="3.20" shape="0.00,-3.20 500.00,-3.20"/>
        <lane id="road_0_1" index="1" disallow="pedestrian" speed="15.60" length="500.00" width="3.20" shape="0.00,0.00 500.00,0.00"/>
        <lane id="road_0_2" index="2" disallow="pedestrian" speed="15.60" length="500.00" width="3.20" shape="0.00,3.20 500.00,3.20"/>
    </edge>
    <edge id="road_1" from="mid" to="end" priority="1" spreadType="center">
        <lane id="road_1_0" index="0" disallow="pedestrian" speed="15.60" length="500.00" width="3.20" shape="500.00,-3.20 1000.00,-3.20"/>
        <lane id="road_1_1" index="1" disallow="pedestrian" speed="15.60" length="500.00" width="3.20" shape="500.00,0.00 1000.00,0.00"/>
        <lane id="road_1_2" index="2" disallow="pedestrian" speed="15.60" length="500.00" width="3.20" shape="500.00,3.20 1000.00,3.20"/>
    </edge>

    <junction id="end" type="dead_end" x="1000.00" y="0.00" incLanes="road_1_0 road_1_1 road_1_2" intLanes="" shape="1000.00,-4.80 1000.00,4.80"/>
    <junction id="mid" type="priority" x="500.00" y="0.00" incLanes="road_0_0 road_0_1 road_0_2" intLanes=":mid_0_0 :mid_0_1 :mid_0_2" shape="500.00,4.80 500.00,-4.80 500.00,4.80">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="start" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,4.80 0.00,-4.80"/>

    <connection from="road_0" to="road_1" fromLane="0" toLane="0" via=":mid_0_0" dir="s" state="M"/>
    <connection from="road_0" to="road_1" fromLane="1" toLane="1" via=":mid_0_1" dir="s" state="M"/>
    <connection from="road_0" to="road_1" fromLane="2" toLane="2" via=":mid_0_2" dir="s" state="M"/>

    <connection from=":mid_0" to="road_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid_0" to="road_1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":mid_0" to="road_1" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
