<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T05:40:30.962697+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="freeway.nod.xml"/>
        <edge-files value="freeway.edg.xml"/>
        <connection-files value="freeway.con.xml"/>
    </input>

    <output>
        <output-file value="/work/main/networks/freeway/freeway.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,-60.00,3700.00,7.40" origBoundary="0.00,-60.00,3700.00,7.40" projParameter="!"/>

    <edge id=":diverge_0" function="internal">
        <lane id=":diverge_0_0" index="0" disallow="pedestrian" speed="24.59" length="2.93" width="3.60" shape="2498.53,-3.60 2501.46,-3.63"/>
    </edge>
    <edge id=":diverge_1" function="internal">
        <lane id=":diverge_1_0" index="0" disallow="pedestrian" speed="24.59" length="3.02" width="3.60" shape="2498.53,0.00 2501.53,0.00"/>
        <lane id=":diverge_1_1" index="1" disallow="pedestrian" speed="24.59" length="3.02" width="3.60" shape="2498.53,3.60 2501.59,3.60"/>
    </edge>
    <edge id=":gore_0" function="internal">
        <lane id=":gore_0_0" index="0" disallow="pedestrian" speed="24.59" length="3.00" width="3.60" shape="998.50,-7.23 1001.50,-7.20"/>
    </edge>
    <edge id=":gore_1" function="internal">
        <lane id=":gore_1_0" index="0" disallow="pedestrian" speed="29.06" length="3.00" width="3.60" shape="998.50,-3.60 1001.50,-3.60"/>
        <lane id=":gore_1_1" index="1" disallow="pedestrian" speed="29.06" length="3.00" width="3.60" shape="998.50,0.00 1001.50,0.00"/>
        <lane id=":gore_1_2" index="2" disallow="pedestrian" speed="29.06" length="3.00" width="3.60" shape="998.50,3.60 1001.50,3.60"/>
    </edge>
    <edge id=":merge_end_0" function="internal">
        <lane id=":merge_end_0_0" index="0" disallow="pedestrian" speed="29.06" length="8.00" width="3.60" shape="1346.00,-3.60 1354.00,-3.60"/>
        <lane id=":merge_end_0_1" index="1" disallow="pedestrian" speed="29.06" length="8.00" width="3.60" shape="1346.00,0.00 1354.00,0.00"/>
        <lane id=":merge_end_0_2" index="2" disallow="pedestrian" speed="29.06" length="8.00" width="3.60" shape="1346.00,3.60 1354.00,3.60"/>
    </edge>

    <edge id="art_eb" from="diverge" to="art_end" priority="3">
        <lane id="art_eb_0" index="0" disallow="pedestrian" speed="20.12" length="1198.44" width="3.60" shape="2501.53,0.00 3700.00,0.00"/>
        <lane id="art_eb_1" index="1" disallow="pedestrian" speed="20.12" length="1198.44" width="3.60" shape="2501.59,3.60 3700.00,3.60"/>
    </edge>
    <edge id="art_wb" from="art_wb_start" to="art_wb_end" priority="3">
        <lane id="art_wb_0" index="0" disallow="pedestrian" speed="20.12" length="1200.00" width="3.60" shape="3700.00,12.80 2500.00,12.80"/>
        <lane id="art_wb_1" index="1" disallow="pedestrian" speed="20.12" length="1200.00" width="3.60" shape="3700.00,9.20 2500.00,9.20"/>
    </edge>
    <edge id="exit" from="diverge" to="exit_end" priority="1" spreadType="center" shape="2500.00,-3.60 2515.00,-3.86 2530.00,-4.63 2545.00,-5.91 2560.00,-7.72 2575.00,-10.05 2590.00,-12.92 2605.00,-16.33 2620.00,-20.31 2635.00,-24.86 2650.00,-30.00 2665.00,-35.14 2680.00,-39.69 2695.00,-43.67 2710.00,-47.08 2725.00,-49.95 2740.00,-52.28 2755.00,-54.09 2770.00,-55.37 2785.00,-56.14 2800.00,-56.40 3050.00,-56.40">
        <lane id="exit_0" index="0" disallow="pedestrian" speed="20.12" length="554.68" width="3.60" shape="2501.46,-3.63 2515.00,-3.86 2530.00,-4.63 2545.00,-5.91 2560.00,-7.72 2575.00,-10.05 2590.00,-12.92 2605.00,-16.33 2620.00,-20.31 2635.00,-24.86 2650.00,-30.00 2665.00,-35.14 2680.00,-39.69 2695.00,-43.67 2710.00,-47.08 2725.00,-49.95 2740.00,-52.28 2755.00,-54.09 2770.00,-55.37 2785.00,-56.14 2800.00,-56.40 3050.00,-56.40"/>
    </edge>
    <edge id="main_in" from="fwy_start" to="gore" priority="3">
        <lane id="main_in_0" index="0" disallow="pedestrian" speed="29.06" length="998.50" width="3.60" shape="0.00,-3.60 998.50,-3.60"/>
        <lane id="main_in_1" index="1" disallow="pedestrian" speed="29.06" length="998.50" width="3.60" shape="0.00,0.00 998.50,0.00"/>
        <lane id="main_in_2" index="2" disallow="pedestrian" speed="29.06" length="998.50" width="3.60" shape="0.00,3.60 998.50,3.60"/>
    </edge>
    <edge id="main_merge" from="gore" to="merge_end" priority="3">
        <lane id="main_merge_0" index="0" disallow="pedestrian" speed="29.06" length="344.50" width="3.60" acceleration="1" shape="1001.50,-7.20 1346.00,-7.20"/>
        <lane id="main_merge_1" index="1" disallow="pedestrian" speed="29.06" length="344.50" width="3.60" shape="1001.50,-3.60 1346.00,-3.60"/>
        <lane id="main_merge_2" index="2" disallow="pedestrian" speed="29.06" length="344.50" width="3.60" shape="1001.50,0.00 1346.00,0.00"/>
        <lane id="main_merge_3" index="3" disallow="pedestrian" speed="29.06" length="344.50" width="3.60" shape="1001.50,3.60 1346.00,3.60"/>
    </edge>
    <edge id="main_out" from="merge_end" to="diverge" priority="3">
        <lane id="main_out_0" index="0" disallow="pedestrian" speed="29.06" length="1144.53" width="3.60" shape="1354.00,-3.60 2498.53,-3.60"/>
        <lane id="main_out_1" index="1" disallow="pedestrian" speed="29.06" length="1144.53" width="3.60" shape="1354.00,0.00 2498.53,0.00"/>
        <lane id="main_out_2" index="2" disallow="pedestrian" speed="29.06" length="1144.53" width="3.60" shape="1354.00,3.60 2498.53,3.60"/>
    </edge>
    <edge id="ramp" from="ramp_start" to="gore" priority="1" spreadType="center" shape="450.00,-60.00 700.00,-60.00 715.00,-59.74 730.00,-58.97 745.00,-57.69 760.00,-55.88 775.00,-53.55 790.00,-50.68 805.00,-47.27 820.00,-43.29 835.00,-38.74 850.00,-33.60 865.00,-28.46 880.00,-23.91 895.00,-19.93 910.00,-16.52 925.00,-13.65 940.00,-11.32 955.00,-9.51 970.00,-8.23 985.00,-7.46 1000.00,-7.20">
        <lane id="ramp_0" index="0" disallow="pedestrian" speed="20.12" length="554.64" width="3.60" shape="450.00,-60.00 700.00,-60.00 715.00,-59.74 730.00,-58.97 745.00,-57.69 760.00,-55.88 775.00,-53.55 790.00,-50.68 805.00,-47.27 820.00,-43.29 835.00,-38.74 850.00,-33.60 865.00,-28.46 880.00,-23.91 895.00,-19.93 910.00,-16.52 925.00,-13.65 940.00,-11.32 955.00,-9.51 970.00,-8.23 985.00,-7.46 998.50,-7.23"/>
    </edge>

    <junction id="art_end" type="dead_end" x="3700.00" y="5.40" incLanes="art_eb_0 art_eb_1" intLanes="" shape="3700.00,-1.80 3700.00,5.40"/>
    <junction id="art_wb_end" type="dead_end" x="2500.00" y="7.40" incLanes="art_wb_0 art_wb_1" intLanes="" shape="2500.00,14.60 2500.00,7.40"/>
    <junction id="art_wb_start" type="dead_end" x="3700.00" y="7.40" incLanes="" intLanes="" shape="3700.00,7.40 3700.00,14.60"/>
    <junction id="diverge" type="priority" x="2500.00" y="5.40" incLanes="main_out_0 main_out_1 main_out_2" intLanes=":diverge_0_0 :diverge_1_0 :diverge_1_1" shape="2501.62,5.40 2501.43,-5.43 2498.53,-5.40 2498.53,5.40">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="exit_end" type="dead_end" x="3050.00" y="-56.40" incLanes="exit_0" intLanes="" shape="3050.00,-58.20 3050.00,-54.60"/>
    <junction id="fwy_start" type="dead_end" x="0.00" y="5.40" incLanes="" intLanes="" shape="0.00,5.40 0.00,-5.40"/>
    <junction id="gore" type="priority" x="1000.00" y="5.40" incLanes="ramp_0 main_in_0 main_in_1 main_in_2" intLanes=":gore_0_0 :gore_1_0 :gore_1_1 :gore_1_2" shape="1001.50,5.40 1001.50,-9.00 998.50,-9.03 998.50,5.40">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="merge_end" type="priority" x="1350.00" y="5.40" incLanes="main_merge_0 main_merge_1 main_merge_2 main_merge_3" intLanes=":merge_end_0_0 :merge_end_0_1 :merge_end_0_2" shape="1354.00,5.40 1354.00,-5.40 1350.95,-6.33 1349.05,-8.07 1347.81,-8.73 1346.00,-9.00 1346.00,5.40">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="ramp_start" type="dead_end" x="450.00" y="-60.00" incLanes="" intLanes="" shape="450.00,-58.20 450.00,-61.80"/>

    <connection from="main_in" to="main_merge" fromLane="0" toLane="1" via=":gore_1_0" dir="s" state="M"/>
    <connection from="main_in" to="main_merge" fromLane="1" toLane="2" via=":gore_1_1" dir="s" state="M"/>
    <connection from="main_in" to="main_merge" fromLane="2" toLane="3" via=":gore_1_2" dir="s" state="M"/>
    <connection from="main_merge" to="main_out" fromLane="1" toLane="0" via=":merge_end_0_0" dir="s" state="M"/>
    <connection from="main_merge" to="main_out" fromLane="2" toLane="1" via=":merge_end_0_1" dir="s" state="M"/>
    <connection from="main_merge" to="main_out" fromLane="3" toLane="2" via=":merge_end_0_2" dir="s" state="M"/>
    <connection from="main_out" to="exit" fromLane="0" toLane="0" via=":diverge_0_0" dir="s" state="M"/>
    <connection from="main_out" to="art_eb" fromLane="1" toLane="0" via=":diverge_1_0" dir="s" state="M"/>
    <connection from="main_out" to="art_eb" fromLane="2" toLane="1" via=":diverge_1_1" dir="s" state="M"/>
    <connection from="ramp" to="main_merge" fromLane="0" toLane="0" via=":gore_0_0" dir="s" state="M"/>

    <connection from=":diverge_0" to="exit" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":diverge_1" to="art_eb" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":diverge_1" to="art_eb" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":gore_0" to="main_merge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gore_1" to="main_merge" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":gore_1" to="main_merge" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":gore_1" to="main_merge" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":merge_end_0" to="main_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":merge_end_0" to="main_out" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":merge_end_0" to="main_out" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
