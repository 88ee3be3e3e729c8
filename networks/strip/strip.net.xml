<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T14:38:27.563807+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="strip.nod.xml"/>
        <edge-files value="strip.edg.xml"/>
        <connection-files value="strip.con.xml"/>
        <tllogic-files value="strip.tll.xml"/>
        <type-files value="strip.typ.xml"/>
    </input>

    <output>
        <output-file value="/work/main/networks/strip/strip.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <tls_building>
        <tls.default-type value="static"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <pedestrian>
        <crossings.guess value="true"/>
        <walkingareas value="true"/>
    </pedestrian>

    <report>
        <verbose value="false"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-250.00,-21.84,250.00,2621.84" origBoundary="-250.00,-21.84,250.00,2621.84" projParameter="!"/>

    <type id="boulevard" priority="3" numLanes="3" speed="15.60" disallow="pedestrian" oneway="1" width="3.20" sidewalkWidth="3.00"/>
    <type id="cross" priority="2" numLanes="2" speed="13.90" disallow="pedestrian" oneway="1" width="3.20" sidewalkWidth="2.00"/>
    <type id="driveway" priority="1" numLanes="1" speed="5.60" disallow="pedestrian" oneway="1" width="3.50"/>
    <type id="turnaround" priority="1" numLanes="1" speed="5.60" disallow="pedestrian" oneway="1" width="3.20"/>

    <edge id=":flamingo_0" function="internal">
        <lane id=":flamingo_0_0" index="0" disallow="pedestrian" speed="10.00" length="18.71" width="3.20" shape="-11.00,1618.40 -11.91,1612.45 -14.65,1608.20 -19.21,1605.65 -21.60,1605.33"/>
    </edge>
    <edge id=":flamingo_1" function="internal">
        <lane id=":flamingo_1_0" index="0" disallow="pedestrian" speed="15.60" length="36.80" width="3.20" shape="-11.00,1618.40 -11.00,1581.60"/>
        <lane id=":flamingo_1_1" index="1" disallow="pedestrian" speed="15.60" length="36.80" width="3.20" shape="-7.80,1618.40 -7.80,1581.60"/>
        <lane id=":flamingo_1_2" index="2" disallow="pedestrian" speed="15.60" length="36.80" width="3.20" shape="-4.60,1618.40 -4.60,1581.60"/>
    </edge>
    <edge id=":flamingo_4" function="internal">
        <lane id=":flamingo_4_0" index="0" disallow="pedestrian" speed="12.82" length="11.66" width="3.20" shape="-1.40,1618.40 0.29,1609.65 2.02,1607.51"/>
    </edge>
    <edge id=":flamingo_18" function="internal">
        <lane id=":flamingo_18_0" index="0" disallow="pedestrian" speed="10.00" length="4.04" width="3.20" shape="-21.60,1605.33 -25.60,1604.80"/>
    </edge>
    <edge id=":flamingo_19" function="internal">
        <lane id=":flamingo_19_0" index="0" disallow="pedestrian" speed="12.82" length="26.41" width="3.20" shape="2.02,1607.51 5.35,1603.40 13.79,1599.65 25.60,1598.40"/>
    </edge>
    <edge id=":flamingo_5" function="internal">
        <lane id=":flamingo_5_0" index="0" disallow="pedestrian" speed="10.00" length="18.70" width="3.20" shape="25.60,1604.80 19.21,1605.65 14.65,1608.20 11.91,1612.45 11.61,1614.40"/>
    </edge>
    <edge id=":flamingo_6" function="internal">
        <lane id=":flamingo_6_0" index="0" disallow="pedestrian" speed="13.90" length="51.20" width="3.20" shape="25.60,1604.80 -25.60,1604.80"/>
        <lane id=":flamingo_6_1" index="1" disallow="pedestrian" speed="13.90" length="51.20" width="3.20" shape="25.60,1601.60 -25.60,1601.60"/>
    </edge>
    <edge id=":flamingo_8" function="internal">
        <lane id=":flamingo_8_0" index="0" disallow="pedestrian" speed="13.26" length="7.47" width="3.20" shape="25.60,1601.60 18.16,1600.90"/>
    </edge>
    <edge id=":flamingo_20" function="internal">
        <lane id=":flamingo_20_0" index="0" disallow="pedestrian" speed="10.00" length="4.05" width="3.20" shape="11.61,1614.40 11.00,1618.40"/>
    </edge>
    <edge id=":flamingo_21" function="internal">
        <lane id=":flamingo_21_0" index="0" disallow="pedestrian" speed="13.26" length="33.34" width="3.20" shape="18.16,1600.90 12.39,1600.35 2.95,1596.60 -2.71,1590.35 -4.60,1581.60"/>
    </edge>
    <edge id=":flamingo_9" function="internal">
        <lane id=":flamingo_9_0" index="0" disallow="pedestrian" speed="10.00" length="18.71" width="3.20" shape="11.00,1581.60 11.91,1587.55 14.65,1591.80 19.21,1594.35 21.60,1594.67"/>
    </edge>
    <edge id=":flamingo_10" function="internal">
        <lane id=":flamingo_10_0" index="0" disallow="pedestrian" speed="15.60" length="36.80" width="3.20" shape="11.00,1581.60 11.00,1618.40"/>
        <lane id=":flamingo_10_1" index="1" disallow="pedestrian" speed="15.60" length="36.80" width="3.20" shape="7.80,1581.60 7.80,1618.40"/>
        <lane id=":flamingo_10_2" index="2" disallow="pedestrian" speed="15.60" length="36.80" width="3.20" shape="4.60,1581.60 4.60,1618.40"/>
    </edge>
    <edge id=":flamingo_13" function="internal">
        <lane id=":flamingo_13_0" index="0" disallow="pedestrian" speed="12.82" length="11.66" width="3.20" shape="1.40,1581.60 -0.29,1590.35 -2.02,1592.49"/>
    </edge>
    <edge id=":flamingo_22" function="internal">
        <lane id=":flamingo_22_0" index="0" disallow="pedestrian" speed="10.00" length="4.04" width="3.20" shape="21.60,1594.67 25.60,1595.20"/>
    </edge>
    <edge id=":flamingo_23" function="internal">
        <lane id=":flamingo_23_0" index="0" disallow="pedestrian" speed="12.82" length="26.41" width="3.20" shape="-2.02,1592.49 -5.35,1596.60 -13.79,1600.35 -25.60,1601.60"/>
    </edge>
    <edge id=":flamingo_14" function="internal">
        <lane id=":flamingo_14_0" index="0" disallow="pedestrian" speed="10.00" length="18.70" width="3.20" shape="-25.60,1595.20 -19.21,1594.35 -14.65,1591.80 -11.91,1587.55 -11.61,1585.60"/>
    </edge>
    <edge id=":flamingo_15" function="internal">
        <lane id=":flamingo_15_0" index="0" disallow="pedestrian" speed="13.90" length="51.20" width="3.20" shape="-25.60,1595.20 25.60,1595.20"/>
        <lane id=":flamingo_15_1" index="1" disallow="pedestrian" speed="13.90" length="51.20" width="3.20" shape="-25.60,1598.40 25.60,1598.40"/>
    </edge>
    <edge id=":flamingo_17" function="internal">
        <lane id=":flamingo_17_0" index="0" disallow="pedestrian" speed="13.26" length="7.47" width="3.20" shape="-25.60,1598.40 -18.16,1599.10"/>
    </edge>
    <edge id=":flamingo_24" function="internal">
        <lane id=":flamingo_24_0" index="0" disallow="pedestrian" speed="10.00" length="4.05" width="3.20" shape="-11.61,1585.60 -11.00,1581.60"/>
    </edge>
    <edge id=":flamingo_25" function="internal">
        <lane id=":flamingo_25_0" index="0" disallow="pedestrian" speed="13.26" length="33.34" width="3.20" shape="-18.16,1599.10 -12.39,1599.65 -2.95,1603.40 2.71,1609.65 4.60,1618.40"/>
    </edge>
    <edge id=":flamingo_c0" function="crossing" crossingEdges="sb_flamingo_pocket">
        <lane id=":flamingo_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="0.20,1616.40 -12.60,1616.40" outlineShape="0.30,1618.40 -12.60,1618.40 -12.96,1614.73 -13.08,1614.40 0.20,1614.40 0.20,1618.40 0.20,1614.40"/>
    </edge>
    <edge id=":flamingo_c1" function="crossing" crossingEdges="nb_flamingo_sands">
        <lane id=":flamingo_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="12.60,1616.40 3.00,1616.40" outlineShape="12.70,1618.40 3.00,1618.40 3.00,1614.40 3.00,1618.40 3.00,1614.40 13.08,1614.40 12.96,1614.73"/>
    </edge>
    <edge id=":flamingo_c2" function="crossing" crossingEdges="flamingo_east_out flamingo_east_in">
        <lane id=":flamingo_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="23.60,1593.60 23.60,1606.40" outlineShape="25.60,1593.50 25.60,1606.50 21.63,1606.73 21.60,1593.26"/>
    </edge>
    <edge id=":flamingo_c3" function="crossing" crossingEdges="nb_flamingo_pocket">
        <lane id=":flamingo_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-0.20,1583.60 12.60,1583.60" outlineShape="-0.30,1581.60 12.70,1581.60 12.96,1585.27 13.08,1585.60 -0.20,1585.60 -0.20,1581.60 -0.20,1585.60"/>
    </edge>
    <edge id=":flamingo_c4" function="crossing" crossingEdges="sb_flamingo_hotelW">
        <lane id=":flamingo_c4_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="-12.60,1583.60 -3.00,1583.60" outlineShape="-12.70,1581.60 -3.00,1581.60 -3.00,1585.60 -3.00,1581.60 -3.00,1585.60 -13.08,1585.60 -12.96,1585.27"/>
    </edge>
    <edge id=":flamingo_c5" function="crossing" crossingEdges="flamingo_west_out flamingo_west_in">
        <lane id=":flamingo_c5_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-23.60,1606.40 -23.60,1593.60" outlineShape="-25.60,1606.50 -25.60,1593.50 -21.63,1593.27 -21.60,1606.74"/>
    </edge>
    <edge id=":flamingo_w0" function="walkingarea">
        <lane id=":flamingo_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.11" width="4.00" shape="-25.60,1606.40 -25.60,1608.40 -15.60,1618.40 -12.60,1618.40 -12.96,1614.73 -14.04,1611.73 -15.85,1609.40 -18.38,1607.73 -21.63,1606.73"/>
    </edge>
    <edge id=":flamingo_w1" function="walkingarea">
        <lane id=":flamingo_w1_0" index="0" allow="pedestrian" speed="2.78" length="11.11" width="4.00" shape="12.60,1618.40 15.60,1618.40 25.60,1608.40 25.60,1606.40 21.63,1606.73 18.38,1607.73 15.85,1609.40 14.04,1611.73 12.96,1614.73"/>
    </edge>
    <edge id=":flamingo_w2" function="walkingarea">
        <lane id=":flamingo_w2_0" index="0" allow="pedestrian" speed="2.78" length="11.11" width="4.00" shape="25.60,1593.60 25.60,1591.60 15.60,1581.60 12.60,1581.60 12.96,1585.27 14.04,1588.27 15.85,1590.60 18.38,1592.27 21.63,1593.27"/>
    </edge>
    <edge id=":flamingo_w3" function="walkingarea">
        <lane id=":flamingo_w3_0" index="0" allow="pedestrian" speed="2.78" length="11.11" width="4.00" shape="-12.60,1581.60 -15.60,1581.60 -25.60,1591.60 -25.60,1593.60 -21.63,1593.27 -18.38,1592.27 -15.85,1590.60 -14.04,1588.27 -12.96,1585.27"/>
    </edge>
    <edge id=":flamingo_w4" function="walkingarea">
        <lane id=":flamingo_w4_0" index="0" allow="pedestrian" speed="2.78" length="2.80" width="4.00" shape="3.00,1614.40 3.00,1618.40 0.20,1618.40 0.20,1614.40"/>
    </edge>
    <edge id=":flamingo_w5" function="walkingarea">
        <lane id=":flamingo_w5_0" index="0" allow="pedestrian" speed="2.78" length="2.80" width="4.00" shape="-3.00,1585.60 -3.00,1581.60 -0.20,1581.60 -0.20,1585.60"/>
    </edge>
    <edge id=":flamingo_east_w0" function="walkingarea">
        <lane id=":flamingo_east_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="250.00,1606.40 250.00,1608.40 250.00,1591.60 250.00,1593.60"/>
    </edge>
    <edge id=":flamingo_nbp_0" function="internal">
        <lane id=":flamingo_nbp_0_0" index="0" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="11.00,1516.00 11.00,1524.00"/>
        <lane id=":flamingo_nbp_0_1" index="1" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="7.80,1516.00 7.80,1524.00"/>
        <lane id=":flamingo_nbp_0_2" index="2" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="4.60,1516.00 4.60,1524.00"/>
        <lane id=":flamingo_nbp_0_3" index="3" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="4.60,1516.00 4.10,1518.46 3.00,1520.00 1.90,1521.54 1.40,1524.00"/>
    </edge>
    <edge id=":flamingo_nbp_w0" function="walkingarea">
        <lane id=":flamingo_nbp_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="3.00" shape="12.60,1524.00 15.60,1524.00 15.60,1516.00 12.60,1516.00"/>
    </edge>
    <edge id=":flamingo_sbp_0" function="internal">
        <lane id=":flamingo_sbp_0_0" index="0" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="-11.00,1684.00 -11.00,1676.00"/>
        <lane id=":flamingo_sbp_0_1" index="1" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="-7.80,1684.00 -7.80,1676.00"/>
        <lane id=":flamingo_sbp_0_2" index="2" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="-4.60,1684.00 -4.60,1676.00"/>
        <lane id=":flamingo_sbp_0_3" index="3" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="-4.60,1684.00 -4.10,1681.54 -3.00,1680.00 -1.90,1678.46 -1.40,1676.00"/>
    </edge>
    <edge id=":flamingo_sbp_w0" function="walkingarea">
        <lane id=":flamingo_sbp_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="3.00" shape="-12.60,1676.00 -15.60,1676.00 -15.60,1684.00 -12.60,1684.00"/>
    </edge>
    <edge id=":flamingo_west_w0" function="walkingarea">
        <lane id=":flamingo_west_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="-250.00,1593.60 -250.00,1591.60 -250.00,1608.40 -250.00,1606.40"/>
    </edge>
    <edge id=":harmon_0" function="internal">
        <lane id=":harmon_0_0" index="0" disallow="pedestrian" speed="10.00" length="18.71" width="3.20" shape="-11.00,1018.40 -11.91,1012.45 -14.65,1008.20 -19.21,1005.65 -21.60,1005.33"/>
    </edge>
    <edge id=":harmon_1" function="internal">
        <lane id=":harmon_1_0" index="0" disallow="pedestrian" speed="15.60" length="36.80" width="3.20" shape="-11.00,1018.40 -11.00,981.60"/>
        <lane id=":harmon_1_1" index="1" disallow="pedestrian" speed="15.60" length="36.80" width="3.20" shape="-7.80,1018.40 -7.80,981.60"/>
        <lane id=":harmon_1_2" index="2" disallow="pedestrian" speed="15.60" length="36.80" width="3.20" shape="-4.60,1018.40 -4.60,981.60"/>
    </edge>
    <edge id=":harmon_4" function="internal">
        <lane id=":harmon_4_0" index="0" disallow="pedestrian" speed="12.82" length="11.66" width="3.20" shape="-1.40,1018.40 0.29,1009.65 2.02,1007.51"/>
    </edge>
    <edge id=":harmon_18" function="internal">
        <lane id=":harmon_18_0" index="0" disallow="pedestrian" speed="10.00" length="4.04" width="3.20" shape="-21.60,1005.33 -25.60,1004.80"/>
    </edge>
    <edge id=":harmon_19" function="internal">
        <lane id=":harmon_19_0" index="0" disallow="pedestrian" speed="12.82" length="26.41" width="3.20" shape="2.02,1007.51 5.35,1003.40 13.79,999.65 25.60,998.40"/>
    </edge>
    <edge id=":harmon_5" function="internal">
        <lane id=":harmon_5_0" index="0" disallow="pedestrian" speed="10.00" length="18.70" width="3.20" shape="25.60,1004.80 19.21,1005.65 14.65,1008.20 11.91,1012.45 11.61,1014.40"/>
    </edge>
    <edge id=":harmon_6" function="internal">
        <lane id=":harmon_6_0" index="0" disallow="pedestrian" speed="13.90" length="51.20" width="3.20" shape="25.60,1004.80 -25.60,1004.80"/>
        <lane id=":harmon_6_1" index="1" disallow="pedestrian" speed="13.90" length="51.20" width="3.20" shape="25.60,1001.60 -25.60,1001.60"/>
    </edge>
    <edge id=":harmon_8" function="internal">
        <lane id=":harmon_8_0" index="0" disallow="pedestrian" speed="13.26" length="7.47" width="3.20" shape="25.60,1001.60 18.16,1000.90"/>
    </edge>
    <edge id=":harmon_20" function="internal">
        <lane id=":harmon_20_0" index="0" disallow="pedestrian" speed="10.00" length="4.05" width="3.20" shape="11.61,1014.40 11.00,1018.40"/>
    </edge>
    <edge id=":harmon_21" function="internal">
        <lane id=":harmon_21_0" index="0" disallow="pedestrian" speed="13.26" length="33.34" width="3.20" shape="18.16,1000.90 12.39,1000.35 2.95,996.60 -2.71,990.35 -4.60,981.60"/>
    </edge>
    <edge id=":harmon_9" function="internal">
        <lane id=":harmon_9_0" index="0" disallow="pedestrian" speed="10.00" length="18.71" width="3.20" shape="11.00,981.60 11.91,987.55 14.65,991.80 19.21,994.35 21.60,994.67"/>
    </edge>
    <edge id=":harmon_10" function="internal">
        <lane id=":harmon_10_0" index="0" disallow="pedestrian" speed="15.60" length="36.80" width="3.20" shape="11.00,981.60 11.00,1018.40"/>
        <lane id=":harmon_10_1" index="1" disallow="pedestrian" speed="15.60" length="36.80" width="3.20" shape="7.80,981.60 7.80,1018.40"/>
        <lane id=":harmon_10_2" index="2" disallow="pedestrian" speed="15.60" length="36.80" width="3.20" shape="4.60,981.60 4.60,1018.40"/>
    </edge>
    <edge id=":harmon_13" function="internal">
        <lane id=":harmon_13_0" index="0" disallow="pedestrian" speed="12.82" length="11.66" width="3.20" shape="1.40,981.60 -0.29,990.35 -2.02,992.49"/>
    </edge>
    <edge id=":harmon_22" function="internal">
        <lane id=":harmon_22_0" index="0" disallow="pedestrian" speed="10.00" length="4.04" width="3.20" shape="21.60,994.67 25.60,995.20"/>
    </edge>
    <edge id=":harmon_23" function="internal">
        <lane id=":harmon_23_0" index="0" disallow="pedestrian" speed="12.82" length="26.41" width="3.20" shape="-2.02,992.49 -5.35,996.60 -13.79,1000.35 -25.60,1001.60"/>
    </edge>
    <edge id=":harmon_14" function="internal">
        <lane id=":harmon_14_0" index="0" disallow="pedestrian" speed="10.00" length="18.70" width="3.20" shape="-25.60,995.20 -19.21,994.35 -14.65,991.80 -11.91,987.55 -11.61,985.60"/>
    </edge>
    <edge id=":harmon_15" function="internal">
        <lane id=":harmon_15_0" index="0" disallow="pedestrian" speed="13.90" length="51.20" width="3.20" shape="-25.60,995.20 25.60,995.20"/>
        <lane id=":harmon_15_1" index="1" disallow="pedestrian" speed="13.90" length="51.20" width="3.20" shape="-25.60,998.40 25.60,998.40"/>
    </edge>
    <edge id=":harmon_17" function="internal">
        <lane id=":harmon_17_0" index="0" disallow="pedestrian" speed="13.26" length="7.47" width="3.20" shape="-25.60,998.40 -18.16,999.10"/>
    </edge>
    <edge id=":harmon_24" function="internal">
        <lane id=":harmon_24_0" index="0" disallow="pedestrian" speed="10.00" length="4.05" width="3.20" shape="-11.61,985.60 -11.00,981.60"/>
    </edge>
    <edge id=":harmon_25" function="internal">
        <lane id=":harmon_25_0" index="0" disallow="pedestrian" speed="13.26" length="33.34" width="3.20" shape="-18.16,999.10 -12.39,999.65 -2.95,1003.40 2.71,1009.65 4.60,1018.40"/>
    </edge>
    <edge id=":harmon_c0" function="crossing" crossingEdges="sb_harmon_pocket">
        <lane id=":harmon_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="0.20,1016.40 -12.60,1016.40" outlineShape="0.30,1018.40 -12.70,1018.40 -12.96,1014.73 -13.08,1014.40 0.20,1014.40 0.20,1018.40 0.20,1014.40"/>
    </edge>
    <edge id=":harmon_c1" function="crossing" crossingEdges="nb_harmon_mid">
        <lane id=":harmon_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="12.60,1016.40 3.00,1016.40" outlineShape="12.70,1018.40 3.00,1018.40 3.00,1014.40 3.00,1018.40 3.00,1014.40 13.08,1014.40 12.96,1014.73"/>
    </edge>
    <edge id=":harmon_c2" function="crossing" crossingEdges="harmon_east_out harmon_east_in">
        <lane id=":harmon_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="23.60,993.60 23.60,1006.40" outlineShape="25.60,993.60 25.60,1006.40 21.63,1006.73 21.60,993.26"/>
    </edge>
    <edge id=":harmon_c3" function="crossing" crossingEdges="nb_harmon_pocket">
        <lane id=":harmon_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-0.20,983.60 12.60,983.60" outlineShape="-0.30,981.60 12.70,981.60 12.96,985.27 13.08,985.60 -0.20,985.60 -0.20,981.60 -0.20,985.60"/>
    </edge>
    <edge id=":harmon_c4" function="crossing" crossingEdges="sb_harmon_tropicana">
        <lane id=":harmon_c4_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="-12.60,983.60 -3.00,983.60" outlineShape="-12.70,981.60 -3.00,981.60 -3.00,985.60 -3.00,981.60 -3.00,985.60 -13.08,985.60 -12.96,985.27"/>
    </edge>
    <edge id=":harmon_c5" function="crossing" crossingEdges="harmon_west_out harmon_west_in">
        <lane id=":harmon_c5_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-23.60,1006.40 -23.60,993.60" outlineShape="-25.60,1006.40 -25.60,993.60 -21.63,993.27 -21.60,1006.74"/>
    </edge>
    <edge id=":harmon_w0" function="walkingarea">
        <lane id=":harmon_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.11" width="4.00" shape="-25.60,1006.40 -25.60,1008.40 -15.60,1018.40 -12.60,1018.40 -12.96,1014.73 -14.04,1011.73 -15.85,1009.40 -18.38,1007.73 -21.63,1006.73"/>
    </edge>
    <edge id=":harmon_w1" function="walkingarea">
        <lane id=":harmon_w1_0" index="0" allow="pedestrian" speed="2.78" length="11.11" width="4.00" shape="12.60,1018.40 15.60,1018.40 25.60,1008.40 25.60,1006.40 21.63,1006.73 18.38,1007.73 15.85,1009.40 14.04,1011.73 12.96,1014.73"/>
    </edge>
    <edge id=":harmon_w2" function="walkingarea">
        <lane id=":harmon_w2_0" index="0" allow="pedestrian" speed="2.78" length="11.11" width="4.00" shape="25.60,993.60 25.60,991.60 15.60,981.60 12.60,981.60 12.96,985.27 14.04,988.27 15.85,990.60 18.38,992.27 21.63,993.27"/>
    </edge>
    <edge id=":harmon_w3" function="walkingarea">
        <lane id=":harmon_w3_0" index="0" allow="pedestrian" speed="2.78" length="11.11" width="4.00" shape="-12.60,981.60 -15.60,981.60 -25.60,991.60 -25.60,993.60 -21.63,993.27 -18.38,992.27 -15.85,990.60 -14.04,988.27 -12.96,985.27"/>
    </edge>
    <edge id=":harmon_w4" function="walkingarea">
        <lane id=":harmon_w4_0" index="0" allow="pedestrian" speed="2.78" length="2.80" width="4.00" shape="3.00,1014.40 3.00,1018.40 0.20,1018.40 0.20,1014.40"/>
    </edge>
    <edge id=":harmon_w5" function="walkingarea">
        <lane id=":harmon_w5_0" index="0" allow="pedestrian" speed="2.78" length="2.80" width="4.00" shape="-3.00,985.60 -3.00,981.60 -0.20,981.60 -0.20,985.60"/>
    </edge>
    <edge id=":harmon_east_w0" function="walkingarea">
        <lane id=":harmon_east_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="250.00,1006.40 250.00,1008.40 250.00,991.60 250.00,993.60"/>
    </edge>
    <edge id=":harmon_nbp_0" function="internal">
        <lane id=":harmon_nbp_0_0" index="0" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="11.00,916.00 11.00,924.00"/>
        <lane id=":harmon_nbp_0_1" index="1" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="7.80,916.00 7.80,924.00"/>
        <lane id=":harmon_nbp_0_2" index="2" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="4.60,916.00 4.60,924.00"/>
        <lane id=":harmon_nbp_0_3" index="3" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="4.60,916.00 4.10,918.46 3.00,920.00 1.90,921.54 1.40,924.00"/>
    </edge>
    <edge id=":harmon_nbp_w0" function="walkingarea">
        <lane id=":harmon_nbp_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="3.00" shape="12.60,924.00 15.60,924.00 15.60,916.00 12.60,916.00"/>
    </edge>
    <edge id=":harmon_sbp_0" function="internal">
        <lane id=":harmon_sbp_0_0" index="0" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="-11.00,1084.00 -11.00,1076.00"/>
        <lane id=":harmon_sbp_0_1" index="1" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="-7.80,1084.00 -7.80,1076.00"/>
        <lane id=":harmon_sbp_0_2" index="2" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="-4.60,1084.00 -4.60,1076.00"/>
        <lane id=":harmon_sbp_0_3" index="3" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="-4.60,1084.00 -4.10,1081.54 -3.00,1080.00 -1.90,1078.46 -1.40,1076.00"/>
    </edge>
    <edge id=":harmon_sbp_w0" function="walkingarea">
        <lane id=":harmon_sbp_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="3.00" shape="-12.60,1076.00 -15.60,1076.00 -15.60,1084.00 -12.60,1084.00"/>
    </edge>
    <edge id=":harmon_west_w0" function="walkingarea">
        <lane id=":harmon_west_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="-250.00,993.60 -250.00,991.60 -250.00,1008.40 -250.00,1006.40"/>
    </edge>
    <edge id=":hotelE_a_0" function="internal">
        <lane id=":hotelE_a_0_0" index="0" disallow="pedestrian" speed="4.14" length="2.17" width="3.50" shape="50.59,633.35 51.10,633.61 51.46,633.97 51.68,634.43 51.75,635.00"/>
    </edge>
    <edge id=":hotelE_b_0" function="internal">
        <lane id=":hotelE_b_0_0" index="0" disallow="pedestrian" speed="4.14" length="2.17" width="3.50" shape="51.75,765.00 51.68,765.57 51.46,766.03 51.10,766.39 50.59,766.65"/>
    </edge>
    <edge id=":hotelE_in_0" function="internal">
        <lane id=":hotelE_in_0_0" index="0" disallow="pedestrian" speed="7.06" length="3.98" width="3.50" shape="11.00,617.56 11.41,618.46 12.65,619.44 13.90,620.08"/>
    </edge>
    <edge id=":hotelE_in_1" function="internal">
        <lane id=":hotelE_in_1_0" index="0" disallow="pedestrian" speed="15.60" length="6.71" width="3.20" shape="11.00,617.56 11.00,624.27"/>
        <lane id=":hotelE_in_1_1" index="1" disallow="pedestrian" speed="15.60" length="6.71" width="3.20" shape="7.80,617.56 7.80,624.27"/>
        <lane id=":hotelE_in_1_2" index="2" disallow="pedestrian" speed="15.60" length="6.71" width="3.20" shape="4.60,617.56 4.60,624.27"/>
    </edge>
    <edge id=":hotelE_in_4" function="internal">
        <lane id=":hotelE_in_4_0" index="0" disallow="pedestrian" speed="7.06" length="4.01" width="3.50" shape="13.90,620.08 14.71,620.49 17.60,621.63"/>
    </edge>
    <edge id=":hotelE_in_c0" function="crossing" crossingEdges="hotelE_entry">
        <lane id=":hotelE_in_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="16.30,619.31 15.13,622.61" outlineShape="18.19,619.98 17.01,623.27 15.66,622.87 14.56,622.69 13.70,622.74 13.09,623.02 12.72,623.53 12.67,623.84 13.24,621.94 14.42,618.64 14.37,618.76 15.04,619.02 16.32,619.42 17.44,619.75"/>
    </edge>
    <edge id=":hotelE_in_w0" function="walkingarea">
        <lane id=":hotelE_in_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="12.60,624.27 15.60,624.27 17.01,623.27 15.66,622.87 14.56,622.69 13.70,622.74 13.09,623.02 12.72,623.53"/>
    </edge>
    <edge id=":hotelE_in_w1" function="walkingarea">
        <lane id=":hotelE_in_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.81" width="4.00" shape="18.19,619.98 15.60,617.56 12.60,617.56 12.95,618.06 13.84,618.56 15.04,619.02 16.32,619.42 17.44,619.75"/>
    </edge>
    <edge id=":hotelE_out_0" function="internal">
        <lane id=":hotelE_out_0_0" index="0" disallow="pedestrian" speed="7.09" length="7.99" width="3.20" shape="17.60,778.37 14.71,779.51 12.65,780.56 11.41,781.54 11.00,782.44"/>
    </edge>
    <edge id=":hotelE_out_1" function="internal">
        <lane id=":hotelE_out_1_0" index="0" disallow="pedestrian" speed="15.60" length="6.71" width="3.20" shape="11.00,775.73 11.00,782.44"/>
        <lane id=":hotelE_out_1_1" index="1" disallow="pedestrian" speed="15.60" length="6.71" width="3.20" shape="7.80,775.73 7.80,782.44"/>
        <lane id=":hotelE_out_1_2" index="2" disallow="pedestrian" speed="15.60" length="6.71" width="3.20" shape="4.60,775.73 4.60,782.44"/>
    </edge>
    <edge id=":hotelE_out_c0" function="crossing" crossingEdges="hotelE_exit">
        <lane id=":hotelE_out_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="15.13,777.39 16.30,780.69" outlineShape="17.01,776.73 18.19,780.02 14.80,782.44 15.60,782.44 18.16,780.05 14.42,781.36 13.24,778.06 12.67,776.16 12.72,776.47 13.09,776.98 13.70,777.26 14.56,777.31 15.66,777.13"/>
    </edge>
    <edge id=":hotelE_out_w0" function="walkingarea">
        <lane id=":hotelE_out_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.81" width="4.00" shape="12.60,782.44 15.60,782.44 18.19,780.02 17.44,780.25 16.32,780.58 15.04,780.98 13.84,781.44 12.95,781.94"/>
    </edge>
    <edge id=":hotelE_out_w1" function="walkingarea">
        <lane id=":hotelE_out_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="17.01,776.73 15.60,775.73 12.60,775.73 12.72,776.47 13.09,776.98 13.70,777.26 14.56,777.31 15.66,777.13"/>
    </edge>
    <edge id=":hotelW_a_0" function="internal">
        <lane id=":hotelW_a_0_0" index="0" disallow="pedestrian" speed="4.14" length="2.17" width="3.50" shape="-50.59,1416.65 -51.10,1416.39 -51.46,1416.03 -51.68,1415.57 -51.75,1415.00"/>
    </edge>
    <edge id=":hotelW_b_0" function="internal">
        <lane id=":hotelW_b_0_0" index="0" disallow="pedestrian" speed="4.14" length="2.17" width="3.50" shape="-51.75,1285.00 -51.68,1284.43 -51.46,1283.97 -51.10,1283.61 -50.59,1283.35"/>
    </edge>
    <edge id=":hotelW_in_0" function="internal">
        <lane id=":hotelW_in_0_0" index="0" disallow="pedestrian" speed="7.06" length="3.98" width="3.50" shape="-11.00,1432.44 -11.41,1431.54 -12.65,1430.56 -13.90,1429.92"/>
    </edge>
    <edge id=":hotelW_in_1" function="internal">
        <lane id=":hotelW_in_1_0" index="0" disallow="pedestrian" speed="15.60" length="6.71" width="3.20" shape="-11.00,1432.44 -11.00,1425.73"/>
        <lane id=":hotelW_in_1_1" index="1" disallow="pedestrian" speed="15.60" length="6.71" width="3.20" shape="-7.80,1432.44 -7.80,1425.73"/>
        <lane id=":hotelW_in_1_2" index="2" disallow="pedestrian" speed="15.60" length="6.71" width="3.20" shape="-4.60,1432.44 -4.60,1425.73"/>
    </edge>
    <edge id=":hotelW_in_4" function="internal">
        <lane id=":hotelW_in_4_0" index="0" disallow="pedestrian" speed="7.06" length="4.01" width="3.50" shape="-13.90,1429.92 -14.71,1429.51 -17.60,1428.37"/>
    </edge>
    <edge id=":hotelW_in_c0" function="crossing" crossingEdges="hotelW_entry">
        <lane id=":hotelW_in_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="-16.30,1430.69 -15.13,1427.39" outlineShape="-18.19,1430.02 -17.01,1426.73 -15.66,1427.13 -14.56,1427.31 -13.70,1427.26 -13.09,1426.98 -12.72,1426.47 -12.67,1426.16 -13.24,1428.06 -14.42,1431.36 -14.80,1432.44 -12.60,1432.44 -12.95,1431.94 -13.84,1431.44 -15.04,1430.98 -16.32,1430.58 -17.44,1430.25"/>
    </edge>
    <edge id=":hotelW_in_w0" function="walkingarea">
        <lane id=":hotelW_in_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.81" width="4.00" shape="-18.19,1430.02 -15.60,1432.44 -12.60,1432.44 -12.95,1431.94 -13.84,1431.44 -15.04,1430.98 -16.32,1430.58 -17.44,1430.25"/>
    </edge>
    <edge id=":hotelW_in_w1" function="walkingarea">
        <lane id=":hotelW_in_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="-12.60,1425.73 -15.60,1425.73 -17.01,1426.73 -15.66,1427.13 -14.56,1427.31 -13.70,1427.26 -13.09,1426.98 -12.72,1426.47"/>
    </edge>
    <edge id=":hotelW_out_0" function="internal">
        <lane id=":hotelW_out_0_0" index="0" disallow="pedestrian" speed="15.60" length="6.71" width="3.20" shape="-11.00,1274.27 -11.00,1267.56"/>
        <lane id=":hotelW_out_0_1" index="1" disallow="pedestrian" speed="15.60" length="6.71" width="3.20" shape="-7.80,1274.27 -7.80,1267.56"/>
        <lane id=":hotelW_out_0_2" index="2" disallow="pedestrian" speed="15.60" length="6.71" width="3.20" shape="-4.60,1274.27 -4.60,1267.56"/>
    </edge>
    <edge id=":hotelW_out_3" function="internal">
        <lane id=":hotelW_out_3_0" index="0" disallow="pedestrian" speed="7.09" length="7.99" width="3.20" shape="-17.60,1271.63 -14.71,1270.49 -12.65,1269.44 -11.41,1268.46 -11.00,1267.56"/>
    </edge>
    <edge id=":hotelW_out_c0" function="crossing" crossingEdges="hotelW_exit">
        <lane id=":hotelW_out_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="-15.13,1272.61 -16.30,1269.31" outlineShape="-17.01,1273.27 -18.19,1269.98 -14.80,1267.56 -15.60,1267.56 -18.19,1269.98 -14.42,1268.64 -13.24,1271.94 -12.67,1273.84 -12.72,1273.53 -13.09,1273.02 -13.70,1272.74 -14.56,1272.69 -15.66,1272.87"/>
    </edge>
    <edge id=":hotelW_out_w0" function="walkingarea">
        <lane id=":hotelW_out_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="-17.01,1273.27 -15.60,1274.27 -12.60,1274.27 -12.72,1273.53 -13.09,1273.02 -13.70,1272.74 -14.56,1272.69 -15.66,1272.87"/>
    </edge>
    <edge id=":hotelW_out_w1" function="walkingarea">
        <lane id=":hotelW_out_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.81" width="4.00" shape="-12.60,1267.56 -15.60,1267.56 -18.19,1269.98 -17.44,1269.75 -16.32,1269.42 -15.04,1269.02 -13.84,1268.56 -12.95,1268.06"/>
    </edge>
    <edge id=":midblock_0" function="internal">
        <lane id=":midblock_0_0" index="0" disallow="pedestrian" speed="15.60" length="4.00" width="3.20" shape="-11.00,1202.00 -11.00,1198.00"/>
        <lane id=":midblock_0_1" index="1" disallow="pedestrian" speed="15.60" length="4.00" width="3.20" shape="-7.80,1202.00 -7.80,1198.00"/>
        <lane id=":midblock_0_2" index="2" disallow="pedestrian" speed="15.60" length="4.00" width="3.20" shape="-4.60,1202.00 -4.60,1198.00"/>
    </edge>
    <edge id=":midblock_3" function="internal">
        <lane id=":midblock_3_0" index="0" disallow="pedestrian" speed="15.60" length="4.00" width="3.20" shape="11.00,1198.00 11.00,1202.00"/>
        <lane id=":midblock_3_1" index="1" disallow="pedestrian" speed="15.60" length="4.00" width="3.20" shape="7.80,1198.00 7.80,1202.00"/>
        <lane id=":midblock_3_2" index="2" disallow="pedestrian" speed="15.60" length="4.00" width="3.20" shape="4.60,1198.00 4.60,1202.00"/>
    </edge>
    <edge id=":midblock_c0" function="crossing" crossingEdges="nb_harmon_mid">
        <lane id=":midblock_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="3.00,1200.00 12.60,1200.00" outlineShape="3.00,1198.00 12.60,1198.00 12.60,1202.00 15.60,1202.00 15.60,1198.00 12.60,1198.00 12.60,1202.00 3.00,1202.00 3.00,1198.00 3.00,1202.00"/>
    </edge>
    <edge id=":midblock_c1" function="crossing" crossingEdges="sb_mid_harmon">
        <lane id=":midblock_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="-12.60,1200.00 -3.00,1200.00" outlineShape="-12.70,1198.00 -3.00,1198.00 -3.00,1202.00 -3.00,1198.00 -3.00,1202.00 -12.60,1202.00"/>
    </edge>
    <edge id=":midblock_w0" function="walkingarea">
        <lane id=":midblock_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.00" width="4.00" shape="-12.60,1202.00 -12.60,1198.00 -15.60,1198.00 -15.60,1202.00 -12.60,1202.00"/>
    </edge>
    <edge id=":midblock_w1" function="walkingarea">
        <lane id=":midblock_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.00" width="4.00" shape="12.60,1202.00 15.60,1202.00 15.60,1198.00 12.60,1198.00 12.60,1202.00"/>
    </edge>
    <edge id=":midblock_w2" function="walkingarea">
        <lane id=":midblock_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="-3.00,1202.00 -3.00,1198.00 3.00,1198.00 3.00,1202.00"/>
    </edge>
    <edge id=":nb_end_0" function="internal">
        <lane id=":nb_end_0_0" index="0" disallow="pedestrian" speed="10.60" length="4.11" width="3.20" shape="4.60,2600.00 4.60,2601.22 4.67,2602.05 4.87,2602.86 5.30,2604.00"/>
    </edge>
    <edge id=":nb_start_0" function="internal">
        <lane id=":nb_start_0_0" index="0" disallow="pedestrian" speed="10.60" length="4.11" width="3.20" shape="5.30,-4.00 4.87,-2.86 4.67,-2.05 4.60,-1.22 4.60,0.00"/>
    </edge>
    <edge id=":sands_0" function="internal">
        <lane id=":sands_0_0" index="0" disallow="pedestrian" speed="10.00" length="18.71" width="3.20" shape="-11.00,2168.40 -11.91,2162.45 -14.65,2158.20 -19.21,2155.65 -21.60,2155.33"/>
    </edge>
    <edge id=":sands_1" function="internal">
        <lane id=":sands_1_0" index="0" disallow="pedestrian" speed="15.60" length="36.80" width="3.20" shape="-11.00,2168.40 -11.00,2131.60"/>
        <lane id=":sands_1_1" index="1" disallow="pedestrian" speed="15.60" length="36.80" width="3.20" shape="-7.80,2168.40 -7.80,2131.60"/>
        <lane id=":sands_1_2" index="2" disallow="pedestrian" speed="15.60" length="36.80" width="3.20" shape="-4.60,2168.40 -4.60,2131.60"/>
    </edge>
    <edge id=":sands_4" function="internal">
        <lane id=":sands_4_0" index="0" disallow="pedestrian" speed="12.82" length="11.66" width="3.20" shape="-1.40,2168.40 0.29,2159.65 2.02,2157.51"/>
    </edge>
    <edge id=":sands_18" function="internal">
        <lane id=":sands_18_0" index="0" disallow="pedestrian" speed="10.00" length="4.04" width="3.20" shape="-21.60,2155.33 -25.60,2154.80"/>
    </edge>
    <edge id=":sands_19" function="internal">
        <lane id=":sands_19_0" index="0" disallow="pedestrian" speed="12.82" length="26.41" width="3.20" shape="2.02,2157.51 5.35,2153.40 13.79,2149.65 25.60,2148.40"/>
    </edge>
    <edge id=":sands_5" function="internal">
        <lane id=":sands_5_0" index="0" disallow="pedestrian" speed="10.00" length="18.70" width="3.20" shape="25.60,2154.80 19.21,2155.65 14.65,2158.20 11.91,2162.45 11.61,2164.40"/>
    </edge>
    <edge id=":sands_6" function="internal">
        <lane id=":sands_6_0" index="0" disallow="pedestrian" speed="13.90" length="51.20" width="3.20" shape="25.60,2154.80 -25.60,2154.80"/>
        <lane id=":sands_6_1" index="1" disallow="pedestrian" speed="13.90" length="51.20" width="3.20" shape="25.60,2151.60 -25.60,2151.60"/>
    </edge>
    <edge id=":sands_8" function="internal">
        <lane id=":sands_8_0" index="0" disallow="pedestrian" speed="13.26" length="7.47" width="3.20" shape="25.60,2151.60 18.16,2150.90"/>
    </edge>
    <edge id=":sands_20" function="internal">
        <lane id=":sands_20_0" index="0" disallow="pedestrian" speed="10.00" length="4.05" width="3.20" shape="11.61,2164.40 11.00,2168.40"/>
    </edge>
    <edge id=":sands_21" function="internal">
        <lane id=":sands_21_0" index="0" disallow="pedestrian" speed="13.26" length="33.34" width="3.20" shape="18.16,2150.90 12.39,2150.35 2.95,2146.60 -2.71,2140.35 -4.60,2131.60"/>
    </edge>
    <edge id=":sands_9" function="internal">
        <lane id=":sands_9_0" index="0" disallow="pedestrian" speed="10.00" length="18.71" width="3.20" shape="11.00,2131.60 11.91,2137.55 14.65,2141.80 19.21,2144.35 21.60,2144.67"/>
    </edge>
    <edge id=":sands_10" function="internal">
        <lane id=":sands_10_0" index="0" disallow="pedestrian" speed="15.60" length="36.80" width="3.20" shape="11.00,2131.60 11.00,2168.40"/>
        <lane id=":sands_10_1" index="1" disallow="pedestrian" speed="15.60" length="36.80" width="3.20" shape="7.80,2131.60 7.80,2168.40"/>
        <lane id=":sands_10_2" index="2" disallow="pedestrian" speed="15.60" length="36.80" width="3.20" shape="4.60,2131.60 4.60,2168.40"/>
    </edge>
    <edge id=":sands_13" function="internal">
        <lane id=":sands_13_0" index="0" disallow="pedestrian" speed="12.82" length="11.66" width="3.20" shape="1.40,2131.60 -0.29,2140.35 -2.02,2142.49"/>
    </edge>
    <edge id=":sands_22" function="internal">
        <lane id=":sands_22_0" index="0" disallow="pedestrian" speed="10.00" length="4.04" width="3.20" shape="21.60,2144.67 25.60,2145.20"/>
    </edge>
    <edge id=":sands_23" function="internal">
        <lane id=":sands_23_0" index="0" disallow="pedestrian" speed="12.82" length="26.41" width="3.20" shape="-2.02,2142.49 -5.35,2146.60 -13.79,2150.35 -25.60,2151.60"/>
    </edge>
    <edge id=":sands_14" function="internal">
        <lane id=":sands_14_0" index="0" disallow="pedestrian" speed="10.00" length="18.70" width="3.20" shape="-25.60,2145.20 -19.21,2144.35 -14.65,2141.80 -11.91,2137.55 -11.61,2135.60"/>
    </edge>
    <edge id=":sands_15" function="internal">
        <lane id=":sands_15_0" index="0" disallow="pedestrian" speed="13.90" length="51.20" width="3.20" shape="-25.60,2145.20 25.60,2145.20"/>
        <lane id=":sands_15_1" index="1" disallow="pedestrian" speed="13.90" length="51.20" width="3.20" shape="-25.60,2148.40 25.60,2148.40"/>
    </edge>
    <edge id=":sands_17" function="internal">
        <lane id=":sands_17_0" index="0" disallow="pedestrian" speed="13.26" length="7.47" width="3.20" shape="-25.60,2148.40 -18.16,2149.10"/>
    </edge>
    <edge id=":sands_24" function="internal">
        <lane id=":sands_24_0" index="0" disallow="pedestrian" speed="10.00" length="4.05" width="3.20" shape="-11.61,2135.60 -11.00,2131.60"/>
    </edge>
    <edge id=":sands_25" function="internal">
        <lane id=":sands_25_0" index="0" disallow="pedestrian" speed="13.26" length="33.34" width="3.20" shape="-18.16,2149.10 -12.39,2149.65 -2.95,2153.40 2.71,2159.65 4.60,2168.40"/>
    </edge>
    <edge id=":sands_c0" function="crossing" crossingEdges="sb_sands_pocket">
        <lane id=":sands_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="0.20,2166.40 -12.60,2166.40" outlineShape="0.30,2168.40 -12.60,2168.40 -12.96,2164.73 -13.08,2164.40 0.20,2164.40 0.20,2168.40 0.20,2164.40"/>
    </edge>
    <edge id=":sands_c1" function="crossing" crossingEdges="nb_north">
        <lane id=":sands_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="12.60,2166.40 3.00,2166.40" outlineShape="12.70,2168.40 3.00,2168.40 3.00,2164.40 3.00,2168.40 3.00,2164.40 13.08,2164.40 12.96,2164.73"/>
    </edge>
    <edge id=":sands_c2" function="crossing" crossingEdges="sands_east_out sands_east_in">
        <lane id=":sands_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="23.60,2143.60 23.60,2156.40" outlineShape="25.60,2143.50 25.60,2156.50 21.63,2156.73 21.60,2143.26"/>
    </edge>
    <edge id=":sands_c3" function="crossing" crossingEdges="nb_sands_pocket">
        <lane id=":sands_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-0.20,2133.60 12.60,2133.60" outlineShape="-0.30,2131.60 12.60,2131.60 12.96,2135.27 13.08,2135.60 -0.20,2135.60 -0.20,2131.60 -0.20,2135.60"/>
    </edge>
    <edge id=":sands_c4" function="crossing" crossingEdges="sb_sands_flamingo">
        <lane id=":sands_c4_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="-12.60,2133.60 -3.00,2133.60" outlineShape="-12.70,2131.60 -3.00,2131.60 -3.00,2135.60 -3.00,2131.60 -3.00,2135.60 -13.08,2135.60 -12.96,2135.27"/>
    </edge>
    <edge id=":sands_c5" function="crossing" crossingEdges="sands_west_out sands_west_in">
        <lane id=":sands_c5_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-23.60,2156.40 -23.60,2143.60" outlineShape="-25.60,2156.50 -25.60,2143.50 -21.63,2143.27 -21.60,2156.74"/>
    </edge>
    <edge id=":sands_w0" function="walkingarea">
        <lane id=":sands_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.11" width="4.00" shape="-25.60,2156.40 -25.60,2158.40 -15.60,2168.40 -12.60,2168.40 -12.96,2164.73 -14.04,2161.73 -15.85,2159.40 -18.38,2157.73 -21.63,2156.73"/>
    </edge>
    <edge id=":sands_w1" function="walkingarea">
        <lane id=":sands_w1_0" index="0" allow="pedestrian" speed="2.78" length="11.11" width="4.00" shape="12.60,2168.40 15.60,2168.40 25.60,2158.40 25.60,2156.40 21.63,2156.73 18.38,2157.73 15.85,2159.40 14.04,2161.73 12.96,2164.73"/>
    </edge>
    <edge id=":sands_w2" function="walkingarea">
        <lane id=":sands_w2_0" index="0" allow="pedestrian" speed="2.78" length="11.11" width="4.00" shape="25.60,2143.60 25.60,2141.60 15.60,2131.60 12.60,2131.60 12.96,2135.27 14.04,2138.27 15.85,2140.60 18.38,2142.27 21.63,2143.27"/>
    </edge>
    <edge id=":sands_w3" function="walkingarea">
        <lane id=":sands_w3_0" index="0" allow="pedestrian" speed="2.78" length="11.11" width="4.00" shape="-12.60,2131.60 -15.60,2131.60 -25.60,2141.60 -25.60,2143.60 -21.63,2143.27 -18.38,2142.27 -15.85,2140.60 -14.04,2138.27 -12.96,2135.27"/>
    </edge>
    <edge id=":sands_w4" function="walkingarea">
        <lane id=":sands_w4_0" index="0" allow="pedestrian" speed="2.78" length="2.80" width="4.00" shape="3.00,2164.40 3.00,2168.40 0.20,2168.40 0.20,2164.40"/>
    </edge>
    <edge id=":sands_w5" function="walkingarea">
        <lane id=":sands_w5_0" index="0" allow="pedestrian" speed="2.78" length="2.80" width="4.00" shape="-3.00,2135.60 -3.00,2131.60 -0.20,2131.60 -0.20,2135.60"/>
    </edge>
    <edge id=":sands_east_w0" function="walkingarea">
        <lane id=":sands_east_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="250.00,2156.40 250.00,2158.40 250.00,2141.60 250.00,2143.60"/>
    </edge>
    <edge id=":sands_nbp_0" function="internal">
        <lane id=":sands_nbp_0_0" index="0" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="11.00,2066.00 11.00,2074.00"/>
        <lane id=":sands_nbp_0_1" index="1" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="7.80,2066.00 7.80,2074.00"/>
        <lane id=":sands_nbp_0_2" index="2" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="4.60,2066.00 4.60,2074.00"/>
        <lane id=":sands_nbp_0_3" index="3" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="4.60,2066.00 4.10,2068.46 3.00,2070.00 1.90,2071.54 1.40,2074.00"/>
    </edge>
    <edge id=":sands_nbp_w0" function="walkingarea">
        <lane id=":sands_nbp_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="3.00" shape="12.60,2074.00 15.60,2074.00 15.60,2066.00 12.60,2066.00"/>
    </edge>
    <edge id=":sands_sbp_0" function="internal">
        <lane id=":sands_sbp_0_0" index="0" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="-11.00,2234.00 -11.00,2226.00"/>
        <lane id=":sands_sbp_0_1" index="1" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="-7.80,2234.00 -7.80,2226.00"/>
        <lane id=":sands_sbp_0_2" index="2" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="-4.60,2234.00 -4.60,2226.00"/>
        <lane id=":sands_sbp_0_3" index="3" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="-4.60,2234.00 -4.10,2231.54 -3.00,2230.00 -1.90,2228.46 -1.40,2226.00"/>
    </edge>
    <edge id=":sands_sbp_w0" function="walkingarea">
        <lane id=":sands_sbp_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="3.00" shape="-12.60,2226.00 -15.60,2226.00 -15.60,2234.00 -12.60,2234.00"/>
    </edge>
    <edge id=":sands_west_w0" function="walkingarea">
        <lane id=":sands_west_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="-250.00,2143.60 -250.00,2141.60 -250.00,2158.40 -250.00,2156.40"/>
    </edge>
    <edge id=":sb_end_0" function="internal">
        <lane id=":sb_end_0_0" index="0" disallow="pedestrian" speed="10.60" length="4.11" width="3.20" shape="-4.60,0.00 -4.60,-1.22 -4.67,-2.05 -4.87,-2.86 -5.30,-4.00"/>
    </edge>
    <edge id=":sb_start_0" function="internal">
        <lane id=":sb_start_0_0" index="0" disallow="pedestrian" speed="10.60" length="4.11" width="3.20" shape="-5.30,2604.00 -4.87,2602.86 -4.67,2602.05 -4.60,2601.22 -4.60,2600.00"/>
    </edge>
    <edge id=":tropicana_0" function="internal">
        <lane id=":tropicana_0_0" index="0" disallow="pedestrian" speed="10.00" length="18.71" width="3.20" shape="-11.00,468.40 -11.91,462.45 -14.65,458.20 -19.21,455.65 -21.60,455.33"/>
    </edge>
    <edge id=":tropicana_1" function="internal">
        <lane id=":tropicana_1_0" index="0" disallow="pedestrian" speed="15.60" length="36.80" width="3.20" shape="-11.00,468.40 -11.00,431.60"/>
        <lane id=":tropicana_1_1" index="1" disallow="pedestrian" speed="15.60" length="36.80" width="3.20" shape="-7.80,468.40 -7.80,431.60"/>
        <lane id=":tropicana_1_2" index="2" disallow="pedestrian" speed="15.60" length="36.80" width="3.20" shape="-4.60,468.40 -4.60,431.60"/>
    </edge>
    <edge id=":tropicana_4" function="internal">
        <lane id=":tropicana_4_0" index="0" disallow="pedestrian" speed="12.82" length="11.66" width="3.20" shape="-1.40,468.40 0.29,459.65 2.02,457.51"/>
    </edge>
    <edge id=":tropicana_18" function="internal">
        <lane id=":tropicana_18_0" index="0" disallow="pedestrian" speed="10.00" length="4.04" width="3.20" shape="-21.60,455.33 -25.60,454.80"/>
    </edge>
    <edge id=":tropicana_19" function="internal">
        <lane id=":tropicana_19_0" index="0" disallow="pedestrian" speed="12.82" length="26.41" width="3.20" shape="2.02,457.51 5.35,453.40 13.79,449.65 25.60,448.40"/>
    </edge>
    <edge id=":tropicana_5" function="internal">
        <lane id=":tropicana_5_0" index="0" disallow="pedestrian" speed="10.00" length="18.70" width="3.20" shape="25.60,454.80 19.21,455.65 14.65,458.20 11.91,462.45 11.61,464.40"/>
    </edge>
    <edge id=":tropicana_6" function="internal">
        <lane id=":tropicana_6_0" index="0" disallow="pedestrian" speed="13.90" length="51.20" width="3.20" shape="25.60,454.80 -25.60,454.80"/>
        <lane id=":tropicana_6_1" index="1" disallow="pedestrian" speed="13.90" length="51.20" width="3.20" shape="25.60,451.60 -25.60,451.60"/>
    </edge>
    <edge id=":tropicana_8" function="internal">
        <lane id=":tropicana_8_0" index="0" disallow="pedestrian" speed="13.26" length="7.47" width="3.20" shape="25.60,451.60 18.16,450.90"/>
    </edge>
    <edge id=":tropicana_20" function="internal">
        <lane id=":tropicana_20_0" index="0" disallow="pedestrian" speed="10.00" length="4.05" width="3.20" shape="11.61,464.40 11.00,468.40"/>
    </edge>
    <edge id=":tropicana_21" function="internal">
        <lane id=":tropicana_21_0" index="0" disallow="pedestrian" speed="13.26" length="33.34" width="3.20" shape="18.16,450.90 12.39,450.35 2.95,446.60 -2.71,440.35 -4.60,431.60"/>
    </edge>
    <edge id=":tropicana_9" function="internal">
        <lane id=":tropicana_9_0" index="0" disallow="pedestrian" speed="10.00" length="18.71" width="3.20" shape="11.00,431.60 11.91,437.55 14.65,441.80 19.21,444.35 21.60,444.67"/>
    </edge>
    <edge id=":tropicana_10" function="internal">
        <lane id=":tropicana_10_0" index="0" disallow="pedestrian" speed="15.60" length="36.80" width="3.20" shape="11.00,431.60 11.00,468.40"/>
        <lane id=":tropicana_10_1" index="1" disallow="pedestrian" speed="15.60" length="36.80" width="3.20" shape="7.80,431.60 7.80,468.40"/>
        <lane id=":tropicana_10_2" index="2" disallow="pedestrian" speed="15.60" length="36.80" width="3.20" shape="4.60,431.60 4.60,468.40"/>
    </edge>
    <edge id=":tropicana_13" function="internal">
        <lane id=":tropicana_13_0" index="0" disallow="pedestrian" speed="12.82" length="11.66" width="3.20" shape="1.40,431.60 -0.29,440.35 -2.02,442.49"/>
    </edge>
    <edge id=":tropicana_22" function="internal">
        <lane id=":tropicana_22_0" index="0" disallow="pedestrian" speed="10.00" length="4.04" width="3.20" shape="21.60,444.67 25.60,445.20"/>
    </edge>
    <edge id=":tropicana_23" function="internal">
        <lane id=":tropicana_23_0" index="0" disallow="pedestrian" speed="12.82" length="26.41" width="3.20" shape="-2.02,442.49 -5.35,446.60 -13.79,450.35 -25.60,451.60"/>
    </edge>
    <edge id=":tropicana_14" function="internal">
        <lane id=":tropicana_14_0" index="0" disallow="pedestrian" speed="10.00" length="18.70" width="3.20" shape="-25.60,445.20 -19.21,444.35 -14.65,441.80 -11.91,437.55 -11.61,435.60"/>
    </edge>
    <edge id=":tropicana_15" function="internal">
        <lane id=":tropicana_15_0" index="0" disallow="pedestrian" speed="13.90" length="51.20" width="3.20" shape="-25.60,445.20 25.60,445.20"/>
        <lane id=":tropicana_15_1" index="1" disallow="pedestrian" speed="13.90" length="51.20" width="3.20" shape="-25.60,448.40 25.60,448.40"/>
    </edge>
    <edge id=":tropicana_17" function="internal">
        <lane id=":tropicana_17_0" index="0" disallow="pedestrian" speed="13.26" length="7.47" width="3.20" shape="-25.60,448.40 -18.16,449.10"/>
    </edge>
    <edge id=":tropicana_24" function="internal">
        <lane id=":tropicana_24_0" index="0" disallow="pedestrian" speed="10.00" length="4.05" width="3.20" shape="-11.61,435.60 -11.00,431.60"/>
    </edge>
    <edge id=":tropicana_25" function="internal">
        <lane id=":tropicana_25_0" index="0" disallow="pedestrian" speed="13.26" length="33.34" width="3.20" shape="-18.16,449.10 -12.39,449.65 -2.95,453.40 2.71,459.65 4.60,468.40"/>
    </edge>
    <edge id=":tropicana_c0" function="crossing" crossingEdges="sb_tropicana_pocket">
        <lane id=":tropicana_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="0.20,466.40 -12.60,466.40" outlineShape="0.30,468.40 -12.60,468.40 -12.96,464.73 -13.08,464.40 0.20,464.40 0.20,468.40 0.20,464.40"/>
    </edge>
    <edge id=":tropicana_c1" function="crossing" crossingEdges="nb_tropicana_hotelE">
        <lane id=":tropicana_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="12.60,466.40 3.00,466.40" outlineShape="12.70,468.40 3.00,468.40 3.00,464.40 3.00,468.40 3.00,464.40 13.08,464.40 12.96,464.73"/>
    </edge>
    <edge id=":tropicana_c2" function="crossing" crossingEdges="tropicana_east_out tropicana_east_in">
        <lane id=":tropicana_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="23.60,443.60 23.60,456.40" outlineShape="25.60,443.60 25.60,456.40 21.63,456.73 21.60,443.26"/>
    </edge>
    <edge id=":tropicana_c3" function="crossing" crossingEdges="nb_tropicana_pocket">
        <lane id=":tropicana_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-0.20,433.60 12.60,433.60" outlineShape="-0.30,431.60 12.70,431.60 12.96,435.27 13.08,435.60 -0.20,435.60 -0.20,431.60 -0.20,435.60"/>
    </edge>
    <edge id=":tropicana_c4" function="crossing" crossingEdges="sb_south">
        <lane id=":tropicana_c4_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="-12.60,433.60 -3.00,433.60" outlineShape="-12.70,431.60 -3.00,431.60 -3.00,435.60 -3.00,431.60 -3.00,435.60 -13.08,435.60 -12.96,435.27"/>
    </edge>
    <edge id=":tropicana_c5" function="crossing" crossingEdges="tropicana_west_out tropicana_west_in">
        <lane id=":tropicana_c5_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-23.60,456.40 -23.60,443.60" outlineShape="-25.60,456.40 -25.60,443.60 -21.63,443.27 -21.60,456.74"/>
    </edge>
    <edge id=":tropicana_w0" function="walkingarea">
        <lane id=":tropicana_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.11" width="4.00" shape="-25.60,456.40 -25.60,458.40 -15.60,468.40 -12.60,468.40 -12.96,464.73 -14.04,461.73 -15.85,459.40 -18.38,457.73 -21.63,456.73"/>
    </edge>
    <edge id=":tropicana_w1" function="walkingarea">
        <lane id=":tropicana_w1_0" index="0" allow="pedestrian" speed="2.78" length="11.11" width="4.00" shape="12.60,468.40 15.60,468.40 25.60,458.40 25.60,456.40 21.63,456.73 18.38,457.73 15.85,459.40 14.04,461.73 12.96,464.73"/>
    </edge>
    <edge id=":tropicana_w2" function="walkingarea">
        <lane id=":tropicana_w2_0" index="0" allow="pedestrian" speed="2.78" length="11.11" width="4.00" shape="25.60,443.60 25.60,441.60 15.60,431.60 12.60,431.60 12.96,435.27 14.04,438.27 15.85,440.60 18.38,442.27 21.63,443.27"/>
    </edge>
    <edge id=":tropicana_w3" function="walkingarea">
        <lane id=":tropicana_w3_0" index="0" allow="pedestrian" speed="2.78" length="11.11" width="4.00" shape="-12.60,431.60 -15.60,431.60 -25.60,441.60 -25.60,443.60 -21.63,443.27 -18.38,442.27 -15.85,440.60 -14.04,438.27 -12.96,435.27"/>
    </edge>
    <edge id=":tropicana_w4" function="walkingarea">
        <lane id=":tropicana_w4_0" index="0" allow="pedestrian" speed="2.78" length="2.80" width="4.00" shape="3.00,464.40 3.00,468.40 0.20,468.40 0.20,464.40"/>
    </edge>
    <edge id=":tropicana_w5" function="walkingarea">
        <lane id=":tropicana_w5_0" index="0" allow="pedestrian" speed="2.78" length="2.80" width="4.00" shape="-3.00,435.60 -3.00,431.60 -0.20,431.60 -0.20,435.60"/>
    </edge>
    <edge id=":tropicana_east_w0" function="walkingarea">
        <lane id=":tropicana_east_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="250.00,456.40 250.00,458.40 250.00,441.60 250.00,443.60"/>
    </edge>
    <edge id=":tropicana_nbp_0" function="internal">
        <lane id=":tropicana_nbp_0_0" index="0" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="11.00,366.00 11.00,374.00"/>
        <lane id=":tropicana_nbp_0_1" index="1" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="7.80,366.00 7.80,374.00"/>
        <lane id=":tropicana_nbp_0_2" index="2" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="4.60,366.00 4.60,374.00"/>
        <lane id=":tropicana_nbp_0_3" index="3" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="4.60,366.00 4.10,368.46 3.00,370.00 1.90,371.54 1.40,374.00"/>
    </edge>
    <edge id=":tropicana_nbp_w0" function="walkingarea">
        <lane id=":tropicana_nbp_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="3.00" shape="12.60,374.00 15.60,374.00 15.60,366.00 12.60,366.00"/>
    </edge>
    <edge id=":tropicana_sbp_0" function="internal">
        <lane id=":tropicana_sbp_0_0" index="0" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="-11.00,534.00 -11.00,526.00"/>
        <lane id=":tropicana_sbp_0_1" index="1" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="-7.80,534.00 -7.80,526.00"/>
        <lane id=":tropicana_sbp_0_2" index="2" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="-4.60,534.00 -4.60,526.00"/>
        <lane id=":tropicana_sbp_0_3" index="3" disallow="pedestrian" speed="15.60" length="8.20" width="3.20" shape="-4.60,534.00 -4.10,531.54 -3.00,530.00 -1.90,528.46 -1.40,526.00"/>
    </edge>
    <edge id=":tropicana_sbp_w0" function="walkingarea">
        <lane id=":tropicana_sbp_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="3.00" shape="-12.60,526.00 -15.60,526.00 -15.60,534.00 -12.60,534.00"/>
    </edge>
    <edge id=":tropicana_west_w0" function="walkingarea">
        <lane id=":tropicana_west_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="-250.00,443.60 -250.00,441.60 -250.00,458.40 -250.00,456.40"/>
    </edge>

    <edge id="flamingo_east_in" from="flamingo_east" to="flamingo" priority="2" type="cross">
        <lane id="flamingo_east_in_0" index="0" allow="pedestrian" speed="13.90" length="224.40" width="2.00" shape="250.00,1607.40 25.60,1607.40"/>
        <lane id="flamingo_east_in_1" index="1" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="250.00,1604.80 25.60,1604.80"/>
        <lane id="flamingo_east_in_2" index="2" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="250.00,1601.60 25.60,1601.60"/>
    </edge>
    <edge id="flamingo_east_out" from="flamingo" to="flamingo_east" priority="2" type="cross">
        <lane id="flamingo_east_out_0" index="0" allow="pedestrian" speed="13.90" length="224.40" width="2.00" shape="25.60,1592.60 250.00,1592.60"/>
        <lane id="flamingo_east_out_1" index="1" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="25.60,1595.20 250.00,1595.20"/>
        <lane id="flamingo_east_out_2" index="2" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="25.60,1598.40 250.00,1598.40"/>
    </edge>
    <edge id="flamingo_west_in" from="flamingo_west" to="flamingo" priority="2" type="cross">
        <lane id="flamingo_west_in_0" index="0" allow="pedestrian" speed="13.90" length="224.40" width="2.00" shape="-250.00,1592.60 -25.60,1592.60"/>
        <lane id="flamingo_west_in_1" index="1" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="-250.00,1595.20 -25.60,1595.20"/>
        <lane id="flamingo_west_in_2" index="2" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="-250.00,1598.40 -25.60,1598.40"/>
    </edge>
    <edge id="flamingo_west_out" from="flamingo" to="flamingo_west" priority="2" type="cross">
        <lane id="flamingo_west_out_0" index="0" allow="pedestrian" speed="13.90" length="224.40" width="2.00" shape="-25.60,1607.40 -250.00,1607.40"/>
        <lane id="flamingo_west_out_1" index="1" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="-25.60,1604.80 -250.00,1604.80"/>
        <lane id="flamingo_west_out_2" index="2" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="-25.60,1601.60 -250.00,1601.60"/>
    </edge>
    <edge id="harmon_east_in" from="harmon_east" to="harmon" priority="2" type="cross">
        <lane id="harmon_east_in_0" index="0" allow="pedestrian" speed="13.90" length="224.40" width="2.00" shape="250.00,1007.40 25.60,1007.40"/>
        <lane id="harmon_east_in_1" index="1" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="250.00,1004.80 25.60,1004.80"/>
        <lane id="harmon_east_in_2" index="2" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="250.00,1001.60 25.60,1001.60"/>
    </edge>
    <edge id="harmon_east_out" from="harmon" to="harmon_east" priority="2" type="cross">
        <lane id="harmon_east_out_0" index="0" allow="pedestrian" speed="13.90" length="224.40" width="2.00" shape="25.60,992.60 250.00,992.60"/>
        <lane id="harmon_east_out_1" index="1" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="25.60,995.20 250.00,995.20"/>
        <lane id="harmon_east_out_2" index="2" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="25.60,998.40 250.00,998.40"/>
    </edge>
    <edge id="harmon_west_in" from="harmon_west" to="harmon" priority="2" type="cross">
        <lane id="harmon_west_in_0" index="0" allow="pedestrian" speed="13.90" length="224.40" width="2.00" shape="-250.00,992.60 -25.60,992.60"/>
        <lane id="harmon_west_in_1" index="1" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="-250.00,995.20 -25.60,995.20"/>
        <lane id="harmon_west_in_2" index="2" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="-250.00,998.40 -25.60,998.40"/>
    </edge>
    <edge id="harmon_west_out" from="harmon" to="harmon_west" priority="2" type="cross">
        <lane id="harmon_west_out_0" index="0" allow="pedestrian" speed="13.90" length="224.40" width="2.00" shape="-25.60,1007.40 -250.00,1007.40"/>
        <lane id="harmon_west_out_1" index="1" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="-25.60,1004.80 -250.00,1004.80"/>
        <lane id="harmon_west_out_2" index="2" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="-25.60,1001.60 -250.00,1001.60"/>
    </edge>
    <edge id="hotelE_entry" from="hotelE_in" to="hotelE_a" priority="1" type="driveway">
        <lane id="hotelE_entry_0" index="0" disallow="pedestrian" speed="5.60" length="35.01" width="3.50" shape="17.60,621.63 50.59,633.35"/>
    </edge>
    <edge id="hotelE_exit" from="hotelE_b" to="hotelE_out" priority="1" type="driveway">
        <lane id="hotelE_exit_0" index="0" disallow="pedestrian" speed="5.60" length="35.01" width="3.50" shape="50.59,766.65 17.60,778.37"/>
    </edge>
    <edge id="hotelE_porte" from="hotelE_a" to="hotelE_b" priority="1" type="driveway">
        <lane id="hotelE_porte_0" index="0" disallow="pedestrian" speed="5.60" length="130.00" width="3.50" shape="51.75,635.00 51.75,765.00"/>
    </edge>
    <edge id="hotelW_entry" from="hotelW_in" to="hotelW_a" priority="1" type="driveway">
        <lane id="hotelW_entry_0" index="0" disallow="pedestrian" speed="5.60" length="35.01" width="3.50" shape="-17.60,1428.37 -50.59,1416.65"/>
    </edge>
    <edge id="hotelW_exit" from="hotelW_b" to="hotelW_out" priority="1" type="driveway">
        <lane id="hotelW_exit_0" index="0" disallow="pedestrian" speed="5.60" length="35.01" width="3.50" shape="-50.59,1283.35 -17.60,1271.63"/>
    </edge>
    <edge id="hotelW_porte" from="hotelW_a" to="hotelW_b" priority="1" type="driveway">
        <lane id="hotelW_porte_0" index="0" disallow="pedestrian" speed="5.60" length="130.00" width="3.50" shape="-51.75,1415.00 -51.75,1285.00"/>
    </edge>
    <edge id="nb_flamingo_pocket" from="flamingo_nbp" to="flamingo" priority="3" type="boulevard" shape="-0.20,1520.00 -0.20,1600.00">
        <lane id="nb_flamingo_pocket_0" index="0" allow="pedestrian" speed="15.60" length="57.60" width="3.00" shape="14.10,1524.00 14.10,1581.60"/>
        <lane id="nb_flamingo_pocket_1" index="1" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="11.00,1524.00 11.00,1581.60"/>
        <lane id="nb_flamingo_pocket_2" index="2" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="7.80,1524.00 7.80,1581.60"/>
        <lane id="nb_flamingo_pocket_3" index="3" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="4.60,1524.00 4.60,1581.60"/>
        <lane id="nb_flamingo_pocket_4" index="4" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="1.40,1524.00 1.40,1581.60"/>
    </edge>
    <edge id="nb_flamingo_sands" from="flamingo" to="sands_nbp" priority="3" type="boulevard" shape="3.00,1600.00 3.00,2070.00">
        <lane id="nb_flamingo_sands_0" index="0" allow="pedestrian" speed="15.60" length="447.60" width="3.00" shape="14.10,1618.40 14.10,2066.00"/>
        <lane id="nb_flamingo_sands_1" index="1" disallow="pedestrian" speed="15.60" length="447.60" width="3.20" shape="11.00,1618.40 11.00,2066.00"/>
        <lane id="nb_flamingo_sands_2" index="2" disallow="pedestrian" speed="15.60" length="447.60" width="3.20" shape="7.80,1618.40 7.80,2066.00"/>
        <lane id="nb_flamingo_sands_3" index="3" disallow="pedestrian" speed="15.60" length="447.60" width="3.20" shape="4.60,1618.40 4.60,2066.00"/>
    </edge>
    <edge id="nb_harmon_mid" from="harmon" to="midblock" priority="3" type="boulevard" shape="3.00,1000.00 3.00,1200.00">
        <lane id="nb_harmon_mid_0" index="0" allow="pedestrian" speed="15.60" length="179.60" width="3.00" shape="14.10,1018.40 14.10,1198.00"/>
        <lane id="nb_harmon_mid_1" index="1" disallow="pedestrian" speed="15.60" length="179.60" width="3.20" shape="11.00,1018.40 11.00,1198.00"/>
        <lane id="nb_harmon_mid_2" index="2" disallow="pedestrian" speed="15.60" length="179.60" width="3.20" shape="7.80,1018.40 7.80,1198.00"/>
        <lane id="nb_harmon_mid_3" index="3" disallow="pedestrian" speed="15.60" length="179.60" width="3.20" shape="4.60,1018.40 4.60,1198.00"/>
    </edge>
    <edge id="nb_harmon_pocket" from="harmon_nbp" to="harmon" priority="3" type="boulevard" shape="-0.20,920.00 -0.20,1000.00">
        <lane id="nb_harmon_pocket_0" index="0" allow="pedestrian" speed="15.60" length="57.60" width="3.00" shape="14.10,924.00 14.10,981.60"/>
        <lane id="nb_harmon_pocket_1" index="1" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="11.00,924.00 11.00,981.60"/>
        <lane id="nb_harmon_pocket_2" index="2" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="7.80,924.00 7.80,981.60"/>
        <lane id="nb_harmon_pocket_3" index="3" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="4.60,924.00 4.60,981.60"/>
        <lane id="nb_harmon_pocket_4" index="4" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="1.40,924.00 1.40,981.60"/>
    </edge>
    <edge id="nb_hotelE" from="hotelE_in" to="hotelE_out" priority="3" type="boulevard" shape="3.00,620.00 3.00,780.00">
        <lane id="nb_hotelE_0" index="0" allow="pedestrian" speed="15.60" length="151.45" width="3.00" shape="14.10,624.27 14.10,775.73"/>
        <lane id="nb_hotelE_1" index="1" disallow="pedestrian" speed="15.60" length="151.45" width="3.20" shape="11.00,624.27 11.00,775.73"/>
        <lane id="nb_hotelE_2" index="2" disallow="pedestrian" speed="15.60" length="151.45" width="3.20" shape="7.80,624.27 7.80,775.73"/>
        <lane id="nb_hotelE_3" index="3" disallow="pedestrian" speed="15.60" length="151.45" width="3.20" shape="4.60,624.27 4.60,775.73"/>
    </edge>
    <edge id="nb_hotelE_harmon" from="hotelE_out" to="harmon_nbp" priority="3" type="boulevard" shape="3.00,780.00 3.00,920.00">
        <lane id="nb_hotelE_harmon_0" index="0" allow="pedestrian" speed="15.60" length="133.56" width="3.00" shape="14.10,782.44 14.10,916.00"/>
        <lane id="nb_hotelE_harmon_1" index="1" disallow="pedestrian" speed="15.60" length="133.56" width="3.20" shape="11.00,782.44 11.00,916.00"/>
        <lane id="nb_hotelE_harmon_2" index="2" disallow="pedestrian" speed="15.60" length="133.56" width="3.20" shape="7.80,782.44 7.80,916.00"/>
        <lane id="nb_hotelE_harmon_3" index="3" disallow="pedestrian" speed="15.60" length="133.56" width="3.20" shape="4.60,782.44 4.60,916.00"/>
    </edge>
    <edge id="nb_mid_flamingo" from="midblock" to="flamingo_nbp" priority="3" type="boulevard" shape="3.00,1200.00 3.00,1520.00">
        <lane id="nb_mid_flamingo_0" index="0" allow="pedestrian" speed="15.60" length="314.00" width="3.00" shape="14.10,1202.00 14.10,1516.00"/>
        <lane id="nb_mid_flamingo_1" index="1" disallow="pedestrian" speed="15.60" length="314.00" width="3.20" shape="11.00,1202.00 11.00,1516.00"/>
        <lane id="nb_mid_flamingo_2" index="2" disallow="pedestrian" speed="15.60" length="314.00" width="3.20" shape="7.80,1202.00 7.80,1516.00"/>
        <lane id="nb_mid_flamingo_3" index="3" disallow="pedestrian" speed="15.60" length="314.00" width="3.20" shape="4.60,1202.00 4.60,1516.00"/>
    </edge>
    <edge id="nb_north" from="sands" to="nb_end" priority="3" type="boulevard" shape="3.00,2150.00 3.00,2600.00">
        <lane id="nb_north_0" index="0" allow="pedestrian" speed="15.60" length="431.60" width="3.00" shape="14.10,2168.40 14.10,2600.00"/>
        <lane id="nb_north_1" index="1" disallow="pedestrian" speed="15.60" length="431.60" width="3.20" shape="11.00,2168.40 11.00,2600.00"/>
        <lane id="nb_north_2" index="2" disallow="pedestrian" speed="15.60" length="431.60" width="3.20" shape="7.80,2168.40 7.80,2600.00"/>
        <lane id="nb_north_3" index="3" disallow="pedestrian" speed="15.60" length="431.60" width="3.20" shape="4.60,2168.40 4.60,2600.00"/>
    </edge>
    <edge id="nb_sands_pocket" from="sands_nbp" to="sands" priority="3" type="boulevard" shape="-0.20,2070.00 -0.20,2150.00">
        <lane id="nb_sands_pocket_0" index="0" allow="pedestrian" speed="15.60" length="57.60" width="3.00" shape="14.10,2074.00 14.10,2131.60"/>
        <lane id="nb_sands_pocket_1" index="1" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="11.00,2074.00 11.00,2131.60"/>
        <lane id="nb_sands_pocket_2" index="2" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="7.80,2074.00 7.80,2131.60"/>
        <lane id="nb_sands_pocket_3" index="3" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="4.60,2074.00 4.60,2131.60"/>
        <lane id="nb_sands_pocket_4" index="4" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="1.40,2074.00 1.40,2131.60"/>
    </edge>
    <edge id="nb_south" from="nb_start" to="tropicana_nbp" priority="3" type="boulevard" shape="3.00,0.00 3.00,370.00">
        <lane id="nb_south_0" index="0" allow="pedestrian" speed="15.60" length="366.00" width="3.00" shape="14.10,0.00 14.10,366.00"/>
        <lane id="nb_south_1" index="1" disallow="pedestrian" speed="15.60" length="366.00" width="3.20" shape="11.00,0.00 11.00,366.00"/>
        <lane id="nb_south_2" index="2" disallow="pedestrian" speed="15.60" length="366.00" width="3.20" shape="7.80,0.00 7.80,366.00"/>
        <lane id="nb_south_3" index="3" disallow="pedestrian" speed="15.60" length="366.00" width="3.20" shape="4.60,0.00 4.60,366.00"/>
    </edge>
    <edge id="nb_tropicana_hotelE" from="tropicana" to="hotelE_in" priority="3" type="boulevard" shape="3.00,450.00 3.00,620.00">
        <lane id="nb_tropicana_hotelE_0" index="0" allow="pedestrian" speed="15.60" length="149.16" width="3.00" shape="14.10,468.40 14.10,617.56"/>
        <lane id="nb_tropicana_hotelE_1" index="1" disallow="pedestrian" speed="15.60" length="149.16" width="3.20" shape="11.00,468.40 11.00,617.56"/>
        <lane id="nb_tropicana_hotelE_2" index="2" disallow="pedestrian" speed="15.60" length="149.16" width="3.20" shape="7.80,468.40 7.80,617.56"/>
        <lane id="nb_tropicana_hotelE_3" index="3" disallow="pedestrian" speed="15.60" length="149.16" width="3.20" shape="4.60,468.40 4.60,617.56"/>
    </edge>
    <edge id="nb_tropicana_pocket" from="tropicana_nbp" to="tropicana" priority="3" type="boulevard" shape="-0.20,370.00 -0.20,450.00">
        <lane id="nb_tropicana_pocket_0" index="0" allow="pedestrian" speed="15.60" length="57.60" width="3.00" shape="14.10,374.00 14.10,431.60"/>
        <lane id="nb_tropicana_pocket_1" index="1" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="11.00,374.00 11.00,431.60"/>
        <lane id="nb_tropicana_pocket_2" index="2" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="7.80,374.00 7.80,431.60"/>
        <lane id="nb_tropicana_pocket_3" index="3" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="4.60,374.00 4.60,431.60"/>
        <lane id="nb_tropicana_pocket_4" index="4" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="1.40,374.00 1.40,431.60"/>
    </edge>
    <edge id="sands_east_in" from="sands_east" to="sands" priority="2" type="cross">
        <lane id="sands_east_in_0" index="0" allow="pedestrian" speed="13.90" length="224.40" width="2.00" shape="250.00,2157.40 25.60,2157.40"/>
        <lane id="sands_east_in_1" index="1" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="250.00,2154.80 25.60,2154.80"/>
        <lane id="sands_east_in_2" index="2" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="250.00,2151.60 25.60,2151.60"/>
    </edge>
    <edge id="sands_east_out" from="sands" to="sands_east" priority="2" type="cross">
        <lane id="sands_east_out_0" index="0" allow="pedestrian" speed="13.90" length="224.40" width="2.00" shape="25.60,2142.60 250.00,2142.60"/>
        <lane id="sands_east_out_1" index="1" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="25.60,2145.20 250.00,2145.20"/>
        <lane id="sands_east_out_2" index="2" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="25.60,2148.40 250.00,2148.40"/>
    </edge>
    <edge id="sands_west_in" from="sands_west" to="sands" priority="2" type="cross">
        <lane id="sands_west_in_0" index="0" allow="pedestrian" speed="13.90" length="224.40" width="2.00" shape="-250.00,2142.60 -25.60,2142.60"/>
        <lane id="sands_west_in_1" index="1" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="-250.00,2145.20 -25.60,2145.20"/>
        <lane id="sands_west_in_2" index="2" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="-250.00,2148.40 -25.60,2148.40"/>
    </edge>
    <edge id="sands_west_out" from="sands" to="sands_west" priority="2" type="cross">
        <lane id="sands_west_out_0" index="0" allow="pedestrian" speed="13.90" length="224.40" width="2.00" shape="-25.60,2157.40 -250.00,2157.40"/>
        <lane id="sands_west_out_1" index="1" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="-25.60,2154.80 -250.00,2154.80"/>
        <lane id="sands_west_out_2" index="2" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="-25.60,2151.60 -250.00,2151.60"/>
    </edge>
    <edge id="sb_flamingo_hotelW" from="flamingo" to="hotelW_in" priority="3" type="boulevard" shape="-3.00,1600.00 -3.00,1430.00">
        <lane id="sb_flamingo_hotelW_0" index="0" allow="pedestrian" speed="15.60" length="149.16" width="3.00" shape="-14.10,1581.60 -14.10,1432.44"/>
        <lane id="sb_flamingo_hotelW_1" index="1" disallow="pedestrian" speed="15.60" length="149.16" width="3.20" shape="-11.00,1581.60 -11.00,1432.44"/>
        <lane id="sb_flamingo_hotelW_2" index="2" disallow="pedestrian" speed="15.60" length="149.16" width="3.20" shape="-7.80,1581.60 -7.80,1432.44"/>
        <lane id="sb_flamingo_hotelW_3" index="3" disallow="pedestrian" speed="15.60" length="149.16" width="3.20" shape="-4.60,1581.60 -4.60,1432.44"/>
    </edge>
    <edge id="sb_flamingo_pocket" from="flamingo_sbp" to="flamingo" priority="3" type="boulevard" shape="0.20,1680.00 0.20,1600.00">
        <lane id="sb_flamingo_pocket_0" index="0" allow="pedestrian" speed="15.60" length="57.60" width="3.00" shape="-14.10,1676.00 -14.10,1618.40"/>
        <lane id="sb_flamingo_pocket_1" index="1" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="-11.00,1676.00 -11.00,1618.40"/>
        <lane id="sb_flamingo_pocket_2" index="2" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="-7.80,1676.00 -7.80,1618.40"/>
        <lane id="sb_flamingo_pocket_3" index="3" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="-4.60,1676.00 -4.60,1618.40"/>
        <lane id="sb_flamingo_pocket_4" index="4" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="-1.40,1676.00 -1.40,1618.40"/>
    </edge>
    <edge id="sb_harmon_pocket" from="harmon_sbp" to="harmon" priority="3" type="boulevard" shape="0.20,1080.00 0.20,1000.00">
        <lane id="sb_harmon_pocket_0" index="0" allow="pedestrian" speed="15.60" length="57.60" width="3.00" shape="-14.10,1076.00 -14.10,1018.40"/>
        <lane id="sb_harmon_pocket_1" index="1" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="-11.00,1076.00 -11.00,1018.40"/>
        <lane id="sb_harmon_pocket_2" index="2" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="-7.80,1076.00 -7.80,1018.40"/>
        <lane id="sb_harmon_pocket_3" index="3" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="-4.60,1076.00 -4.60,1018.40"/>
        <lane id="sb_harmon_pocket_4" index="4" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="-1.40,1076.00 -1.40,1018.40"/>
    </edge>
    <edge id="sb_harmon_tropicana" from="harmon" to="tropicana_sbp" priority="3" type="boulevard" shape="-3.00,1000.00 -3.00,530.00">
        <lane id="sb_harmon_tropicana_0" index="0" allow="pedestrian" speed="15.60" length="447.60" width="3.00" shape="-14.10,981.60 -14.10,534.00"/>
        <lane id="sb_harmon_tropicana_1" index="1" disallow="pedestrian" speed="15.60" length="447.60" width="3.20" shape="-11.00,981.60 -11.00,534.00"/>
        <lane id="sb_harmon_tropicana_2" index="2" disallow="pedestrian" speed="15.60" length="447.60" width="3.20" shape="-7.80,981.60 -7.80,534.00"/>
        <lane id="sb_harmon_tropicana_3" index="3" disallow="pedestrian" speed="15.60" length="447.60" width="3.20" shape="-4.60,981.60 -4.60,534.00"/>
    </edge>
    <edge id="sb_hotelW" from="hotelW_in" to="hotelW_out" priority="3" type="boulevard" shape="-3.00,1430.00 -3.00,1270.00">
        <lane id="sb_hotelW_0" index="0" allow="pedestrian" speed="15.60" length="151.45" width="3.00" shape="-14.10,1425.73 -14.10,1274.27"/>
        <lane id="sb_hotelW_1" index="1" disallow="pedestrian" speed="15.60" length="151.45" width="3.20" shape="-11.00,1425.73 -11.00,1274.27"/>
        <lane id="sb_hotelW_2" index="2" disallow="pedestrian" speed="15.60" length="151.45" width="3.20" shape="-7.80,1425.73 -7.80,1274.27"/>
        <lane id="sb_hotelW_3" index="3" disallow="pedestrian" speed="15.60" length="151.45" width="3.20" shape="-4.60,1425.73 -4.60,1274.27"/>
    </edge>
    <edge id="sb_hotelW_mid" from="hotelW_out" to="midblock" priority="3" type="boulevard" shape="-3.00,1270.00 -3.00,1200.00">
        <lane id="sb_hotelW_mid_0" index="0" allow="pedestrian" speed="15.60" length="65.56" width="3.00" shape="-14.10,1267.56 -14.10,1202.00"/>
        <lane id="sb_hotelW_mid_1" index="1" disallow="pedestrian" speed="15.60" length="65.56" width="3.20" shape="-11.00,1267.56 -11.00,1202.00"/>
        <lane id="sb_hotelW_mid_2" index="2" disallow="pedestrian" speed="15.60" length="65.56" width="3.20" shape="-7.80,1267.56 -7.80,1202.00"/>
        <lane id="sb_hotelW_mid_3" index="3" disallow="pedestrian" speed="15.60" length="65.56" width="3.20" shape="-4.60,1267.56 -4.60,1202.00"/>
    </edge>
    <edge id="sb_mid_harmon" from="midblock" to="harmon_sbp" priority="3" type="boulevard" shape="-3.00,1200.00 -3.00,1080.00">
        <lane id="sb_mid_harmon_0" index="0" allow="pedestrian" speed="15.60" length="114.00" width="3.00" shape="-14.10,1198.00 -14.10,1084.00"/>
        <lane id="sb_mid_harmon_1" index="1" disallow="pedestrian" speed="15.60" length="114.00" width="3.20" shape="-11.00,1198.00 -11.00,1084.00"/>
        <lane id="sb_mid_harmon_2" index="2" disallow="pedestrian" speed="15.60" length="114.00" width="3.20" shape="-7.80,1198.00 -7.80,1084.00"/>
        <lane id="sb_mid_harmon_3" index="3" disallow="pedestrian" speed="15.60" length="114.00" width="3.20" shape="-4.60,1198.00 -4.60,1084.00"/>
    </edge>
    <edge id="sb_north" from="sb_start" to="sands_sbp" priority="3" type="boulevard" shape="-3.00,2600.00 -3.00,2230.00">
        <lane id="sb_north_0" index="0" allow="pedestrian" speed="15.60" length="366.00" width="3.00" shape="-14.10,2600.00 -14.10,2234.00"/>
        <lane id="sb_north_1" index="1" disallow="pedestrian" speed="15.60" length="366.00" width="3.20" shape="-11.00,2600.00 -11.00,2234.00"/>
        <lane id="sb_north_2" index="2" disallow="pedestrian" speed="15.60" length="366.00" width="3.20" shape="-7.80,2600.00 -7.80,2234.00"/>
        <lane id="sb_north_3" index="3" disallow="pedestrian" speed="15.60" length="366.00" width="3.20" shape="-4.60,2600.00 -4.60,2234.00"/>
    </edge>
    <edge id="sb_sands_flamingo" from="sands" to="flamingo_sbp" priority="3" type="boulevard" shape="-3.00,2150.00 -3.00,1680.00">
        <lane id="sb_sands_flamingo_0" index="0" allow="pedestrian" speed="15.60" length="447.60" width="3.00" shape="-14.10,2131.60 -14.10,1684.00"/>
        <lane id="sb_sands_flamingo_1" index="1" disallow="pedestrian" speed="15.60" length="447.60" width="3.20" shape="-11.00,2131.60 -11.00,1684.00"/>
        <lane id="sb_sands_flamingo_2" index="2" disallow="pedestrian" speed="15.60" length="447.60" width="3.20" shape="-7.80,2131.60 -7.80,1684.00"/>
        <lane id="sb_sands_flamingo_3" index="3" disallow="pedestrian" speed="15.60" length="447.60" width="3.20" shape="-4.60,2131.60 -4.60,1684.00"/>
    </edge>
    <edge id="sb_sands_pocket" from="sands_sbp" to="sands" priority="3" type="boulevard" shape="0.20,2230.00 0.20,2150.00">
        <lane id="sb_sands_pocket_0" index="0" allow="pedestrian" speed="15.60" length="57.60" width="3.00" shape="-14.10,2226.00 -14.10,2168.40"/>
        <lane id="sb_sands_pocket_1" index="1" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="-11.00,2226.00 -11.00,2168.40"/>
        <lane id="sb_sands_pocket_2" index="2" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="-7.80,2226.00 -7.80,2168.40"/>
        <lane id="sb_sands_pocket_3" index="3" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="-4.60,2226.00 -4.60,2168.40"/>
        <lane id="sb_sands_pocket_4" index="4" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="-1.40,2226.00 -1.40,2168.40"/>
    </edge>
    <edge id="sb_south" from="tropicana" to="sb_end" priority="3" type="boulevard" shape="-3.00,450.00 -3.00,0.00">
        <lane id="sb_south_0" index="0" allow="pedestrian" speed="15.60" length="431.60" width="3.00" shape="-14.10,431.60 -14.10,0.00"/>
        <lane id="sb_south_1" index="1" disallow="pedestrian" speed="15.60" length="431.60" width="3.20" shape="-11.00,431.60 -11.00,0.00"/>
        <lane id="sb_south_2" index="2" disallow="pedestrian" speed="15.60" length="431.60" width="3.20" shape="-7.80,431.60 -7.80,0.00"/>
        <lane id="sb_south_3" index="3" disallow="pedestrian" speed="15.60" length="431.60" width="3.20" shape="-4.60,431.60 -4.60,0.00"/>
    </edge>
    <edge id="sb_tropicana_pocket" from="tropicana_sbp" to="tropicana" priority="3" type="boulevard" shape="0.20,530.00 0.20,450.00">
        <lane id="sb_tropicana_pocket_0" index="0" allow="pedestrian" speed="15.60" length="57.60" width="3.00" shape="-14.10,526.00 -14.10,468.40"/>
        <lane id="sb_tropicana_pocket_1" index="1" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="-11.00,526.00 -11.00,468.40"/>
        <lane id="sb_tropicana_pocket_2" index="2" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="-7.80,526.00 -7.80,468.40"/>
        <lane id="sb_tropicana_pocket_3" index="3" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="-4.60,526.00 -4.60,468.40"/>
        <lane id="sb_tropicana_pocket_4" index="4" disallow="pedestrian" speed="15.60" length="57.60" width="3.20" shape="-1.40,526.00 -1.40,468.40"/>
    </edge>
    <edge id="tropicana_east_in" from="tropicana_east" to="tropicana" priority="2" type="cross">
        <lane id="tropicana_east_in_0" index="0" allow="pedestrian" speed="13.90" length="224.40" width="2.00" shape="250.00,457.40 25.60,457.40"/>
        <lane id="tropicana_east_in_1" index="1" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="250.00,454.80 25.60,454.80"/>
        <lane id="tropicana_east_in_2" index="2" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="250.00,451.60 25.60,451.60"/>
    </edge>
    <edge id="tropicana_east_out" from="tropicana" to="tropicana_east" priority="2" type="cross">
        <lane id="tropicana_east_out_0" index="0" allow="pedestrian" speed="13.90" length="224.40" width="2.00" shape="25.60,442.60 250.00,442.60"/>
        <lane id="tropicana_east_out_1" index="1" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="25.60,445.20 250.00,445.20"/>
        <lane id="tropicana_east_out_2" index="2" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="25.60,448.40 250.00,448.40"/>
    </edge>
    <edge id="tropicana_west_in" from="tropicana_west" to="tropicana" priority="2" type="cross">
        <lane id="tropicana_west_in_0" index="0" allow="pedestrian" speed="13.90" length="224.40" width="2.00" shape="-250.00,442.60 -25.60,442.60"/>
        <lane id="tropicana_west_in_1" index="1" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="-250.00,445.20 -25.60,445.20"/>
        <lane id="tropicana_west_in_2" index="2" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="-250.00,448.40 -25.60,448.40"/>
    </edge>
    <edge id="tropicana_west_out" from="tropicana" to="tropicana_west" priority="2" type="cross">
        <lane id="tropicana_west_out_0" index="0" allow="pedestrian" speed="13.90" length="224.40" width="2.00" shape="-25.60,457.40 -250.00,457.40"/>
        <lane id="tropicana_west_out_1" index="1" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="-25.60,454.80 -250.00,454.80"/>
        <lane id="tropicana_west_out_2" index="2" disallow="pedestrian" speed="13.90" length="224.40" width="3.20" shape="-25.60,451.60 -250.00,451.60"/>
    </edge>
    <edge id="uturn_north" from="nb_end" to="sb_start" priority="1" type="turnaround" spreadType="center" shape="4.60,2600.00 4.67,2601.32 4.89,2602.62 5.25,2603.88 5.74,2605.11 6.37,2606.27 7.11,2607.35 7.76,2608.30 8.27,2609.32 8.66,2610.40 8.90,2611.52 9.00,2612.66 8.95,2613.81 8.76,2614.94 8.42,2616.03 7.95,2617.08 7.35,2618.06 6.63,2618.95 5.80,2619.74 4.88,2620.42 3.88,2620.98 2.82,2621.41 1.71,2621.70 0.57,2621.84 -0.57,2621.84 -1.71,2621.70 -2.82,2621.41 -3.88,2620.98 -4.88,2620.42 -5.80,2619.74 -6.63,2618.95 -7.35,2618.06 -7.95,2617.08 -8.42,2616.03 -8.76,2614.94 -8.95,2613.81 -9.00,2612.66 -8.90,2611.52 -8.66,2610.40 -8.27,2609.32 -7.76,2608.30 -7.11,2607.35 -6.37,2606.27 -5.74,2605.11 -5.25,2603.88 -4.89,2602.62 -4.67,2601.32 -4.60,2600.00">
        <lane id="uturn_north_0" index="0" disallow="pedestrian" speed="5.60" length="47.76" width="3.20" shape="5.30,2604.00 5.74,2605.11 6.37,2606.27 7.11,2607.35 7.76,2608.30 8.27,2609.32 8.66,2610.40 8.90,2611.52 9.00,2612.66 8.95,2613.81 8.76,2614.94 8.42,2616.03 7.95,2617.08 7.35,2618.06 6.63,2618.95 5.80,2619.74 4.88,2620.42 3.88,2620.98 2.82,2621.41 1.71,2621.70 0.57,2621.84 -0.57,2621.84 -1.71,2621.70 -2.82,2621.41 -3.88,2620.98 -4.88,2620.42 -5.80,2619.74 -6.63,2618.95 -7.35,2618.06 -7.95,2617.08 -8.42,2616.03 -8.76,2614.94 -8.95,2613.81 -9.00,2612.66 -8.90,2611.52 -8.66,2610.40 -8.27,2609.32 -7.76,2608.30 -7.11,2607.35 -6.37,2606.27 -5.74,2605.11 -5.30,2604.00"/>
    </edge>
    <edge id="uturn_south" from="sb_end" to="nb_start" priority="1" type="turnaround" spreadType="center" shape="-4.60,0.00 -4.67,-1.32 -4.89,-2.62 -5.25,-3.88 -5.74,-5.11 -6.37,-6.27 -7.11,-7.35 -7.76,-8.30 -8.27,-9.32 -8.66,-10.40 -8.90,-11.52 -9.00,-12.66 -8.95,-13.81 -8.76,-14.94 -8.42,-16.03 -7.95,-17.08 -7.35,-18.06 -6.63,-18.95 -5.80,-19.74 -4.88,-20.42 -3.88,-20.98 -2.82,-21.41 -1.71,-21.70 -0.57,-21.84 0.57,-21.84 1.71,-21.70 2.82,-21.41 3.88,-20.98 4.88,-20.42 5.80,-19.74 6.63,-18.95 7.35,-18.06 7.95,-17.08 8.42,-16.03 8.76,-14.94 8.95,-13.81 9.00,-12.66 8.90,-11.52 8.66,-10.40 8.27,-9.32 7.76,-8.30 7.11,-7.35 6.37,-6.27 5.74,-5.11 5.25,-3.88 4.89,-2.62 4.67,-1.32 4.60,0.00">
        <lane id="uturn_south_0" index="0" disallow="pedestrian" speed="5.60" length="47.76" width="3.20" shape="-5.30,-4.00 -5.74,-5.11 -6.37,-6.27 -7.11,-7.35 -7.76,-8.30 -8.27,-9.32 -8.66,-10.40 -8.90,-11.52 -9.00,-12.66 -8.95,-13.81 -8.76,-14.94 -8.42,-16.03 -7.95,-17.08 -7.35,-18.06 -6.63,-18.95 -5.80,-19.74 -4.88,-20.42 -3.88,-20.98 -2.82,-21.41 -1.71,-21.70 -0.57,-21.84 0.57,-21.84 1.71,-21.70 2.82,-21.41 3.88,-20.98 4.88,-20.42 5.80,-19.74 6.63,-18.95 7.35,-18.06 7.95,-17.08 8.42,-16.03 8.76,-14.94 8.95,-13.81 9.00,-12.66 8.90,-11.52 8.66,-10.40 8.27,-9.32 7.76,-8.30 7.11,-7.35 6.37,-6.27 5.74,-5.11 5.30,-4.00"/>
    </edge>

    <tlLogic id="flamingo" type="static" programID="0" offset="74">
        <phase duration="40" state="gGGGgrrrrgGGGgrrrrrrGrrG"/>
        <phase duration="5"  state="gGGGgrrrrgGGGgrrrrrrrrrr"/>
        <phase duration="3"  state="yyyygrrrryyyygrrrrrrrrrr"/>
        <phase duration="10" state="rrrrGrrrrrrrrGrrrrrrrrrr"/>
        <phase duration="3"  state="rrrryrrrrrrrryrrrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="27" state="rrrrrgGGgrrrrrgGGgGGrGGr"/>
        <phase duration="5"  state="rrrrrgGGgrrrrrgGGgrrrrrr"/>
        <phase duration="3"  state="rrrrryyyyrrrrryyyyrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="harmon" type="static" programID="0" offset="35">
        <phase duration="40" state="gGGGgrrrrgGGGgrrrrrrGrrG"/>
        <phase duration="5"  state="gGGGgrrrrgGGGgrrrrrrrrrr"/>
        <phase duration="3"  state="yyyygrrrryyyygrrrrrrrrrr"/>
        <phase duration="10" state="rrrrGrrrrrrrrGrrrrrrrrrr"/>
        <phase duration="3"  state="rrrryrrrrrrrryrrrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="27" state="rrrrrgGGgrrrrrgGGgGGrGGr"/>
        <phase duration="5"  state="rrrrrgGGgrrrrrgGGgrrrrrr"/>
        <phase duration="3"  state="rrrrryyyyrrrrryyyyrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="sands" type="static" programID="0" offset="9">
        <phase duration="40" state="gGGGgrrrrgGGGgrrrrrrGrrG"/>
        <phase duration="5"  state="gGGGgrrrrgGGGgrrrrrrrrrr"/>
        <phase duration="3"  state="yyyygrrrryyyygrrrrrrrrrr"/>
        <phase duration="10" state="rrrrGrrrrrrrrGrrrrrrrrrr"/>
        <phase duration="3"  state="rrrryrrrrrrrryrrrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="27" state="rrrrrgGGgrrrrrgGGgGGrGGr"/>
        <phase duration="5"  state="rrrrrgGGgrrrrrgGGgrrrrrr"/>
        <phase duration="3"  state="rrrrryyyyrrrrryyyyrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="tropicana" type="static" programID="0" offset="0">
        <phase duration="40" state="gGGGgrrrrgGGGgrrrrrrGrrG"/>
        <phase duration="5"  state="gGGGgrrrrgGGGgrrrrrrrrrr"/>
        <phase duration="3"  state="yyyygrrrryyyygrrrrrrrrrr"/>
        <phase duration="10" state="rrrrGrrrrrrrrGrrrrrrrrrr"/>
        <phase duration="3"  state="rrrryrrrrrrrryrrrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="27" state="rrrrrgGGgrrrrrgGGgGGrGGr"/>
        <phase duration="5"  state="rrrrrgGGgrrrrrgGGgrrrrrr"/>
        <phase duration="3"  state="rrrrryyyyrrrrryyyyrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="flamingo" type="traffic_light" x="0.00" y="1600.00" incLanes="sb_flamingo_pocket_0 sb_flamingo_pocket_1 sb_flamingo_pocket_2 sb_flamingo_pocket_3 sb_flamingo_pocket_4 flamingo_east_in_0 flamingo_east_in_1 flamingo_east_in_2 nb_flamingo_pocket_0 nb_flamingo_pocket_1 nb_flamingo_pocket_2 nb_flamingo_pocket_3 nb_flamingo_pocket_4 flamingo_west_in_0 flamingo_west_in_1 flamingo_west_in_2 :flamingo_w4_0 :flamingo_w1_0 :flamingo_w2_0 :flamingo_w5_0 :flamingo_w3_0 :flamingo_w0_0" intLanes=":flamingo_18_0 :flamingo_1_0 :flamingo_1_1 :flamingo_1_2 :flamingo_19_0 :flamingo_20_0 :flamingo_6_0 :flamingo_6_1 :flamingo_21_0 :flamingo_22_0 :flamingo_10_0 :flamingo_10_1 :flamingo_10_2 :flamingo_23_0 :flamingo_24_0 :flamingo_15_0 :flamingo_15_1 :flamingo_25_0 :flamingo_c0_0 :flamingo_c1_0 :flamingo_c2_0 :flamingo_c3_0 :flamingo_c4_0 :flamingo_c5_0" shape="-15.60,1618.40 15.60,1618.40 15.88,1615.34 16.71,1612.84 18.10,1610.90 20.04,1609.51 22.54,1608.68 25.60,1608.40 25.60,1591.60 22.54,1591.32 20.04,1590.49 18.10,1589.10 16.71,1587.16 15.88,1584.66 15.60,1581.60 -15.60,1581.60 -15.88,1584.66 -16.71,1587.16 -18.10,1589.10 -20.04,1590.49 -22.54,1591.32 -25.60,1591.60 -25.60,1608.40 -22.54,1608.68 -20.04,1609.51 -18.10,1610.90 -16.71,1612.84 -15.88,1615.34" radius="10.00">
        <request index="0"  response="100001000000000000000000" foes="100001000000000011000000" cont="1"/>
        <request index="1"  response="010001100100000000000000" foes="010001111110000111000000" cont="0"/>
        <request index="2"  response="010001100000000000000000" foes="010001111110000111000000" cont="0"/>
        <request index="3"  response="010001100000000100000000" foes="010001111110000111000000" cont="0"/>
        <request index="4"  response="000101100001110100000000" foes="000101111001110111000000" cont="1"/>
        <request index="5"  response="000110000001110000000000" foes="000110000001110000000000" cont="1"/>
        <request index="6"  response="100100000011110000011111" foes="100100100011110000011111" cont="0"/>
        <request index="7"  response="100100000011110000011111" foes="100100100011110000011111" cont="0"/>
        <request index="8"  response="010100011011110000011110" foes="010100011011110000011110" cont="1"/>
        <request index="9"  response="001100000000000000000000" foes="001100011000000000000000" cont="1"/>
        <request index="10" response="001010000000000100100000" foes="001010111000000111110000" cont="0"/>
        <request index="11" response="001010000000000100000000" foes="001010111000000111110000" cont="0"/>
        <request index="12" response="001010100000000100000000" foes="001010111000000111110000" cont="0"/>
        <request index="13" response="101000100000000100001110" foes="101000111000000111001110" cont="1"/>
        <request index="14" response="110000000000000000001110" foes="110000000000000000001110" cont="1"/>
        <request index="15" response="100100000011111000011110" foes="100100000011111100011110" cont="0"/>
        <request index="16" response="100100000011111000011110" foes="100100000011111100011110" cont="0"/>
        <request index="17" response="100010000011110011011110" foes="100010000011110011011110" cont="1"/>
        <request index="18" response="000000000000000000000000" foes="000000000000000000011111" cont="0"/>
        <request index="19" response="000000000000000000000000" foes="000000100001110000100000" cont="0"/>
        <request index="20" response="000000000000000000000000" foes="000000011000001111110000" cont="0"/>
        <request index="21" response="000000000000000000000000" foes="000000000011111000000000" cont="0"/>
        <request index="22" response="000000000000000000000000" foes="000000000100000100001110" cont="0"/>
        <request index="23" response="000000000000000000000000" foes="000000111110000011000001" cont="0"/>
    </junction>
    <junction id="flamingo_east" type="dead_end" x="250.00" y="1600.00" incLanes="flamingo_east_out_0 flamingo_east_out_1 flamingo_east_out_2" intLanes="" shape="250.00,1600.00 250.00,1591.60 250.00,1600.00"/>
    <junction id="flamingo_nbp" type="priority" x="7.80" y="1520.00" incLanes="nb_mid_flamingo_0 nb_mid_flamingo_1 nb_mid_flamingo_2 nb_mid_flamingo_3" intLanes=":flamingo_nbp_0_0 :flamingo_nbp_0_1 :flamingo_nbp_0_2 :flamingo_nbp_0_3" shape="-0.20,1524.00 15.60,1524.00 15.60,1516.00 3.00,1516.00 2.17,1519.03 0.63,1520.97 0.04,1522.21">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="flamingo_sbp" type="priority" x="-7.80" y="1680.00" incLanes="sb_sands_flamingo_0 sb_sands_flamingo_1 sb_sands_flamingo_2 sb_sands_flamingo_3" intLanes=":flamingo_sbp_0_0 :flamingo_sbp_0_1 :flamingo_sbp_0_2 :flamingo_sbp_0_3" shape="-15.60,1684.00 -3.00,1684.00 -2.17,1680.97 -0.63,1679.03 -0.04,1677.79 0.20,1676.00 -15.60,1676.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="flamingo_west" type="dead_end" x="-250.00" y="1600.00" incLanes="flamingo_west_out_0 flamingo_west_out_1 flamingo_west_out_2" intLanes="" shape="-250.00,1600.00 -250.00,1608.40 -250.00,1600.00"/>
    <junction id="harmon" type="traffic_light" x="0.00" y="1000.00" incLanes="sb_harmon_pocket_0 sb_harmon_pocket_1 sb_harmon_pocket_2 sb_harmon_pocket_3 sb_harmon_pocket_4 harmon_east_in_0 harmon_east_in_1 harmon_east_in_2 nb_harmon_pocket_0 nb_harmon_pocket_1 nb_harmon_pocket_2 nb_harmon_pocket_3 nb_harmon_pocket_4 harmon_west_in_0 harmon_west_in_1 harmon_west_in_2 :harmon_w4_0 :harmon_w1_0 :harmon_w2_0 :harmon_w5_0 :harmon_w3_0 :harmon_w0_0" intLanes=":harmon_18_0 :harmon_1_0 :harmon_1_1 :harmon_1_2 :harmon_19_0 :harmon_20_0 :harmon_6_0 :harmon_6_1 :harmon_21_0 :harmon_22_0 :harmon_10_0 :harmon_10_1 :harmon_10_2 :harmon_23_0 :harmon_24_0 :harmon_15_0 :harmon_15_1 :harmon_25_0 :harmon_c0_0 :harmon_c1_0 :harmon_c2_0 :harmon_c3_0 :harmon_c4_0 :harmon_c5_0" shape="-15.60,1018.40 15.60,1018.40 15.88,1015.34 16.71,1012.84 18.10,1010.90 20.04,1009.51 22.54,1008.68 25.60,1008.40 25.60,991.60 22.54,991.32 20.04,990.49 18.10,989.10 16.71,987.16 15.88,984.66 15.60,981.60 -15.60,981.60 -15.88,984.66 -16.71,987.16 -18.10,989.10 -20.04,990.49 -22.54,991.32 -25.60,991.60 -25.60,1008.40 -22.54,1008.68 -20.04,1009.51 -18.10,1010.90 -16.71,1012.84 -15.88,1015.34" radius="10.00">
        <request index="0"  response="100001000000000000000000" foes="100001000000000011000000" cont="1"/>
        <request index="1"  response="010001100100000000000000" foes="010001111110000111000000" cont="0"/>
        <request index="2"  response="010001100000000000000000" foes="010001111110000111000000" cont="0"/>
        <request index="3"  response="010001100000000100000000" foes="010001111110000111000000" cont="0"/>
        <request index="4"  response="000101100001110100000000" foes="000101111001110111000000" cont="1"/>
        <request index="5"  response="000110000001110000000000" foes="000110000001110000000000" cont="1"/>
        <request index="6"  response="100100000011110000011111" foes="100100100011110000011111" cont="0"/>
        <request index="7"  response="100100000011110000011111" foes="100100100011110000011111" cont="0"/>
        <request index="8"  response="010100011011110000011110" foes="010100011011110000011110" cont="1"/>
        <request index="9"  response="001100000000000000000000" foes="001100011000000000000000" cont="1"/>
        <request index="10" response="001010000000000100100000" foes="001010111000000111110000" cont="0"/>
        <request index="11" response="001010000000000100000000" foes="001010111000000111110000" cont="0"/>
        <request index="12" response="001010100000000100000000" foes="001010111000000111110000" cont="0"/>
        <request index="13" response="101000100000000100001110" foes="101000111000000111001110" cont="1"/>
        <request index="14" response="110000000000000000001110" foes="110000000000000000001110" cont="1"/>
        <request index="15" response="100100000011111000011110" foes="100100000011111100011110" cont="0"/>
        <request index="16" response="100100000011111000011110" foes="100100000011111100011110" cont="0"/>
        <request index="17" response="100010000011110011011110" foes="100010000011110011011110" cont="1"/>
        <request index="18" response="000000000000000000000000" foes="000000000000000000011111" cont="0"/>
        <request index="19" response="000000000000000000000000" foes="000000100001110000100000" cont="0"/>
        <request index="20" response="000000000000000000000000" foes="000000011000001111110000" cont="0"/>
        <request index="21" response="000000000000000000000000" foes="000000000011111000000000" cont="0"/>
        <request index="22" response="000000000000000000000000" foes="000000000100000100001110" cont="0"/>
        <request index="23" response="000000000000000000000000" foes="000000111110000011000001" cont="0"/>
    </junction>
    <junction id="harmon_east" type="dead_end" x="250.00" y="1000.00" incLanes="harmon_east_out_0 harmon_east_out_1 harmon_east_out_2" intLanes="" shape="250.00,1000.00 250.00,991.60 250.00,1000.00"/>
    <junction id="harmon_nbp" type="priority" x="7.80" y="920.00" incLanes="nb_hotelE_harmon_0 nb_hotelE_harmon_1 nb_hotelE_harmon_2 nb_hotelE_harmon_3" intLanes=":harmon_nbp_0_0 :harmon_nbp_0_1 :harmon_nbp_0_2 :harmon_nbp_0_3" shape="-0.20,924.00 15.60,924.00 15.60,916.00 3.00,916.00 2.17,919.03 0.63,920.97 0.04,922.21">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="harmon_sbp" type="priority" x="-7.80" y="1080.00" incLanes="sb_mid_harmon_0 sb_mid_harmon_1 sb_mid_harmon_2 sb_mid_harmon_3" intLanes=":harmon_sbp_0_0 :harmon_sbp_0_1 :harmon_sbp_0_2 :harmon_sbp_0_3" shape="-15.60,1084.00 -3.00,1084.00 -2.17,1080.97 -0.63,1079.03 -0.04,1077.79 0.20,1076.00 -15.60,1076.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="harmon_west" type="dead_end" x="-250.00" y="1000.00" incLanes="harmon_west_out_0 harmon_west_out_1 harmon_west_out_2" intLanes="" shape="-250.00,1000.00 -250.00,1008.40 -250.00,1000.00"/>
    <junction id="hotelE_a" type="priority" x="50.00" y="635.00" incLanes="hotelE_entry_0" intLanes=":hotelE_a_0_0" shape="50.00,635.00 53.50,635.00 53.24,633.54 52.92,632.94 52.47,632.44 51.88,632.02 51.17,631.70">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="hotelE_b" type="priority" x="50.00" y="765.00" incLanes="hotelE_porte_0" intLanes=":hotelE_b_0_0" shape="53.50,765.00 50.00,765.00 51.17,768.30 52.47,767.56 52.92,767.06 53.24,766.46 53.44,765.78">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="hotelE_in" type="priority" x="7.80" y="620.00" incLanes="nb_tropicana_hotelE_0 nb_tropicana_hotelE_1 nb_tropicana_hotelE_2 nb_tropicana_hotelE_3 :hotelE_in_w1_0" intLanes=":hotelE_in_4_0 :hotelE_in_1_0 :hotelE_in_1_1 :hotelE_in_1_2 :hotelE_in_c0_0" shape="3.00,624.27 15.60,624.27 15.76,623.49 15.95,623.27 16.23,623.16 16.58,623.16 17.01,623.27 18.19,619.98 16.75,619.30 16.25,618.91 15.89,618.49 15.67,618.04 15.60,617.56 3.00,617.56">
        <request index="0" response="10000" foes="10000" cont="1"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00001" cont="0"/>
    </junction>
    <junction id="hotelE_out" type="priority" x="7.80" y="780.00" incLanes="hotelE_exit_0 nb_hotelE_0 nb_hotelE_1 nb_hotelE_2 nb_hotelE_3 :hotelE_out_w1_0" intLanes=":hotelE_out_0_0 :hotelE_out_1_0 :hotelE_out_1_1 :hotelE_out_1_2 :hotelE_out_c0_0" shape="3.00,782.44 15.60,782.44 15.89,781.51 16.25,781.09 16.75,780.70 17.40,780.35 18.19,780.02 17.01,776.73 16.23,776.84 15.95,776.73 15.76,776.51 15.64,776.17 15.60,775.73 3.00,775.73">
        <request index="0" response="01110" foes="11110" cont="0"/>
        <request index="1" response="00000" foes="00001" cont="0"/>
        <request index="2" response="00000" foes="00001" cont="0"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00001" foes="00001" cont="0"/>
    </junction>
    <junction id="hotelW_a" type="priority" x="-50.00" y="1415.00" incLanes="hotelW_entry_0" intLanes=":hotelW_a_0_0" shape="-51.17,1418.30 -50.00,1415.00 -53.50,1415.00 -53.24,1416.46 -52.92,1417.06 -52.47,1417.56 -51.88,1417.98">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="hotelW_b" type="priority" x="-50.00" y="1285.00" incLanes="hotelW_porte_0" intLanes=":hotelW_b_0_0" shape="-53.50,1285.00 -50.00,1285.00 -51.17,1281.70 -52.47,1282.44 -52.92,1282.94 -53.24,1283.54 -53.44,1284.22">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="hotelW_in" type="priority" x="-7.80" y="1430.00" incLanes="sb_flamingo_hotelW_0 sb_flamingo_hotelW_1 sb_flamingo_hotelW_2 sb_flamingo_hotelW_3 :hotelW_in_w0_0" intLanes=":hotelW_in_4_0 :hotelW_in_1_0 :hotelW_in_1_1 :hotelW_in_1_2 :hotelW_in_c0_0" shape="-15.60,1432.44 -3.00,1432.44 -3.00,1425.73 -15.60,1425.73 -15.76,1426.51 -15.95,1426.73 -16.23,1426.84 -16.58,1426.84 -17.01,1426.73 -18.19,1430.02 -16.75,1430.70 -16.25,1431.09 -15.89,1431.51 -15.67,1431.96">
        <request index="0" response="10000" foes="10000" cont="1"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00001" cont="0"/>
    </junction>
    <junction id="hotelW_out" type="priority" x="-7.80" y="1270.00" incLanes="sb_hotelW_0 sb_hotelW_1 sb_hotelW_2 sb_hotelW_3 hotelW_exit_0 :hotelW_out_w0_0" intLanes=":hotelW_out_0_0 :hotelW_out_0_1 :hotelW_out_0_2 :hotelW_out_3_0 :hotelW_out_c0_0" shape="-15.60,1274.27 -3.00,1274.27 -3.00,1267.56 -15.60,1267.56 -15.89,1268.49 -16.25,1268.91 -16.75,1269.30 -17.40,1269.65 -18.19,1269.98 -17.01,1273.27 -16.23,1273.16 -15.95,1273.27 -15.76,1273.49 -15.64,1273.83">
        <request index="0" response="00000" foes="01000" cont="0"/>
        <request index="1" response="00000" foes="01000" cont="0"/>
        <request index="2" response="00000" foes="01000" cont="0"/>
        <request index="3" response="00111" foes="10111" cont="0"/>
        <request index="4" response="01000" foes="01000" cont="0"/>
    </junction>
    <junction id="midblock" type="priority" x="0.00" y="1200.00" incLanes="sb_hotelW_mid_0 sb_hotelW_mid_1 sb_hotelW_mid_2 sb_hotelW_mid_3 nb_harmon_mid_0 nb_harmon_mid_1 nb_harmon_mid_2 nb_harmon_mid_3 :midblock_w2_0 :midblock_w0_0" intLanes=":midblock_0_0 :midblock_0_1 :midblock_0_2 :midblock_3_0 :midblock_3_1 :midblock_3_2 :midblock_c0_0 :midblock_c1_0" shape="-15.60,1202.00 15.60,1202.00 15.60,1198.00 -15.60,1198.00">
        <request index="0" response="10000000" foes="10000000" cont="0"/>
        <request index="1" response="10000000" foes="10000000" cont="0"/>
        <request index="2" response="10000000" foes="10000000" cont="0"/>
        <request index="3" response="01000000" foes="01000000" cont="0"/>
        <request index="4" response="01000000" foes="01000000" cont="0"/>
        <request index="5" response="01000000" foes="01000000" cont="0"/>
        <request index="6" response="00000000" foes="00111000" cont="0"/>
        <request index="7" response="00000000" foes="00000111" cont="0"/>
    </junction>
    <junction id="nb_end" type="priority" x="7.80" y="2600.00" incLanes="nb_north_0 nb_north_1 nb_north_2 nb_north_3" intLanes=":nb_end_0_0" shape="3.00,2600.00 15.60,2600.00 7.80,2604.00 3.50,2604.00" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nb_start" type="priority" x="7.80" y="0.00" incLanes="uturn_south_0" intLanes=":nb_start_0_0" shape="3.00,0.00 15.60,0.00 7.80,-4.00 3.50,-4.00" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="sands" type="traffic_light" x="0.00" y="2150.00" incLanes="sb_sands_pocket_0 sb_sands_pocket_1 sb_sands_pocket_2 sb_sands_pocket_3 sb_sands_pocket_4 sands_east_in_0 sands_east_in_1 sands_east_in_2 nb_sands_pocket_0 nb_sands_pocket_1 nb_sands_pocket_2 nb_sands_pocket_3 nb_sands_pocket_4 sands_west_in_0 sands_west_in_1 sands_west_in_2 :sands_w4_0 :sands_w1_0 :sands_w2_0 :sands_w5_0 :sands_w3_0 :sands_w0_0" intLanes=":sands_18_0 :sands_1_0 :sands_1_1 :sands_1_2 :sands_19_0 :sands_20_0 :sands_6_0 :sands_6_1 :sands_21_0 :sands_22_0 :sands_10_0 :sands_10_1 :sands_10_2 :sands_23_0 :sands_24_0 :sands_15_0 :sands_15_1 :sands_25_0 :sands_c0_0 :sands_c1_0 :sands_c2_0 :sands_c3_0 :sands_c4_0 :sands_c5_0" shape="-15.60,2168.40 15.60,2168.40 15.88,2165.34 16.71,2162.84 18.10,2160.90 20.04,2159.51 22.54,2158.68 25.60,2158.40 25.60,2141.60 22.54,2141.32 20.04,2140.49 18.10,2139.10 16.71,2137.16 15.88,2134.66 15.60,2131.60 -15.60,2131.60 -15.88,2134.66 -16.71,2137.16 -18.10,2139.10 -20.04,2140.49 -22.54,2141.32 -25.60,2141.60 -25.60,2158.40 -22.54,2158.68 -20.04,2159.51 -18.10,2160.90 -16.71,2162.84 -15.88,2165.34" radius="10.00">
        <request index="0"  response="100001000000000000000000" foes="100001000000000011000000" cont="1"/>
        <request index="1"  response="010001100100000000000000" foes="010001111110000111000000" cont="0"/>
        <request index="2"  response="010001100000000000000000" foes="010001111110000111000000" cont="0"/>
        <request index="3"  response="010001100000000100000000" foes="010001111110000111000000" cont="0"/>
        <request index="4"  response="000101100001110100000000" foes="000101111001110111000000" cont="1"/>
        <request index="5"  response="000110000001110000000000" foes="000110000001110000000000" cont="1"/>
        <request index="6"  response="100100000011110000011111" foes="100100100011110000011111" cont="0"/>
        <request index="7"  response="100100000011110000011111" foes="100100100011110000011111" cont="0"/>
        <request index="8"  response="010100011011110000011110" foes="010100011011110000011110" cont="1"/>
        <request index="9"  response="001100000000000000000000" foes="001100011000000000000000" cont="1"/>
        <request index="10" response="001010000000000100100000" foes="001010111000000111110000" cont="0"/>
        <request index="11" response="001010000000000100000000" foes="001010111000000111110000" cont="0"/>
        <request index="12" response="001010100000000100000000" foes="001010111000000111110000" cont="0"/>
        <request index="13" response="101000100000000100001110" foes="101000111000000111001110" cont="1"/>
        <request index="14" response="110000000000000000001110" foes="110000000000000000001110" cont="1"/>
        <request index="15" response="100100000011111000011110" foes="100100000011111100011110" cont="0"/>
        <request index="16" response="100100000011111000011110" foes="100100000011111100011110" cont="0"/>
        <request index="17" response="100010000011110011011110" foes="100010000011110011011110" cont="1"/>
        <request index="18" response="000000000000000000000000" foes="000000000000000000011111" cont="0"/>
        <request index="19" response="000000000000000000000000" foes="000000100001110000100000" cont="0"/>
        <request index="20" response="000000000000000000000000" foes="000000011000001111110000" cont="0"/>
        <request index="21" response="000000000000000000000000" foes="000000000011111000000000" cont="0"/>
        <request index="22" response="000000000000000000000000" foes="000000000100000100001110" cont="0"/>
        <request index="23" response="000000000000000000000000" foes="000000111110000011000001" cont="0"/>
    </junction>
    <junction id="sands_east" type="dead_end" x="250.00" y="2150.00" incLanes="sands_east_out_0 sands_east_out_1 sands_east_out_2" intLanes="" shape="250.00,2150.00 250.00,2141.60 250.00,2150.00"/>
    <junction id="sands_nbp" type="priority" x="7.80" y="2070.00" incLanes="nb_flamingo_sands_0 nb_flamingo_sands_1 nb_flamingo_sands_2 nb_flamingo_sands_3" intLanes=":sands_nbp_0_0 :sands_nbp_0_1 :sands_nbp_0_2 :sands_nbp_0_3" shape="-0.20,2074.00 15.60,2074.00 15.60,2066.00 3.00,2066.00 2.17,2069.03 0.63,2070.97 0.04,2072.21">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="sands_sbp" type="priority" x="-7.80" y="2230.00" incLanes="sb_north_0 sb_north_1 sb_north_2 sb_north_3" intLanes=":sands_sbp_0_0 :sands_sbp_0_1 :sands_sbp_0_2 :sands_sbp_0_3" shape="-15.60,2234.00 -3.00,2234.00 -2.17,2230.97 -0.63,2229.03 -0.04,2227.79 0.20,2226.00 -15.60,2226.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="sands_west" type="dead_end" x="-250.00" y="2150.00" incLanes="sands_west_out_0 sands_west_out_1 sands_west_out_2" intLanes="" shape="-250.00,2150.00 -250.00,2158.40 -250.00,2150.00"/>
    <junction id="sb_end" type="priority" x="-7.80" y="0.00" incLanes="sb_south_0 sb_south_1 sb_south_2 sb_south_3" intLanes=":sb_end_0_0" shape="-3.00,0.00 -15.60,0.00 -7.80,-4.00 -3.50,-4.00" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="sb_start" type="priority" x="-7.80" y="2600.00" incLanes="uturn_north_0" intLanes=":sb_start_0_0" shape="-3.00,2600.00 -15.60,2600.00 -7.80,2604.00 -3.50,2604.00" customShape="1">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="tropicana" type="traffic_light" x="0.00" y="450.00" incLanes="sb_tropicana_pocket_0 sb_tropicana_pocket_1 sb_tropicana_pocket_2 sb_tropicana_pocket_3 sb_tropicana_pocket_4 tropicana_east_in_0 tropicana_east_in_1 tropicana_east_in_2 nb_tropicana_pocket_0 nb_tropicana_pocket_1 nb_tropicana_pocket_2 nb_tropicana_pocket_3 nb_tropicana_pocket_4 tropicana_west_in_0 tropicana_west_in_1 tropicana_west_in_2 :tropicana_w4_0 :tropicana_w1_0 :tropicana_w2_0 :tropicana_w5_0 :tropicana_w3_0 :tropicana_w0_0" intLanes=":tropicana_18_0 :tropicana_1_0 :tropicana_1_1 :tropicana_1_2 :tropicana_19_0 :tropicana_20_0 :tropicana_6_0 :tropicana_6_1 :tropicana_21_0 :tropicana_22_0 :tropicana_10_0 :tropicana_10_1 :tropicana_10_2 :tropicana_23_0 :tropicana_24_0 :tropicana_15_0 :tropicana_15_1 :tropicana_25_0 :tropicana_c0_0 :tropicana_c1_0 :tropicana_c2_0 :tropicana_c3_0 :tropicana_c4_0 :tropicana_c5_0" shape="-15.60,468.40 15.60,468.40 15.88,465.34 16.71,462.84 18.10,460.90 20.04,459.51 22.54,458.68 25.60,458.40 25.60,441.60 22.54,441.32 20.04,440.49 18.10,439.10 16.71,437.16 15.88,434.66 15.60,431.60 -15.60,431.60 -15.88,434.66 -16.71,437.16 -18.10,439.10 -20.04,440.49 -22.54,441.32 -25.60,441.60 -25.60,458.40 -22.54,458.68 -20.04,459.51 -18.10,460.90 -16.71,462.84 -15.88,465.34" radius="10.00">
        <request index="0"  response="100001000000000000000000" foes="100001000000000011000000" cont="1"/>
        <request index="1"  response="010001100100000000000000" foes="010001111110000111000000" cont="0"/>
        <request index="2"  response="010001100000000000000000" foes="010001111110000111000000" cont="0"/>
        <request index="3"  response="010001100000000100000000" foes="010001111110000111000000" cont="0"/>
        <request index="4"  response="000101100001110100000000" foes="000101111001110111000000" cont="1"/>
        <request index="5"  response="000110000001110000000000" foes="000110000001110000000000" cont="1"/>
        <request index="6"  response="100100000011110000011111" foes="100100100011110000011111" cont="0"/>
        <request index="7"  response="100100000011110000011111" foes="100100100011110000011111" cont="0"/>
        <request index="8"  response="010100011011110000011110" foes="010100011011110000011110" cont="1"/>
        <request index="9"  response="001100000000000000000000" foes="001100011000000000000000" cont="1"/>
        <request index="10" response="001010000000000100100000" foes="001010111000000111110000" cont="0"/>
        <request index="11" response="001010000000000100000000" foes="001010111000000111110000" cont="0"/>
        <request index="12" response="001010100000000100000000" foes="001010111000000111110000" cont="0"/>
        <request index="13" response="101000100000000100001110" foes="101000111000000111001110" cont="1"/>
        <request index="14" response="110000000000000000001110" foes="110000000000000000001110" cont="1"/>
        <request index="15" response="100100000011111000011110" foes="100100000011111100011110" cont="0"/>
        <request index="16" response="100100000011111000011110" foes="100100000011111100011110" cont="0"/>
        <request index="17" response="100010000011110011011110" foes="100010000011110011011110" cont="1"/>
        <request index="18" response="000000000000000000000000" foes="000000000000000000011111" cont="0"/>
        <request index="19" response="000000000000000000000000" foes="000000100001110000100000" cont="0"/>
        <request index="20" response="000000000000000000000000" foes="000000011000001111110000" cont="0"/>
        <request index="21" response="000000000000000000000000" foes="000000000011111000000000" cont="0"/>
        <request index="22" response="000000000000000000000000" foes="000000000100000100001110" cont="0"/>
        <request index="23" response="000000000000000000000000" foes="000000111110000011000001" cont="0"/>
    </junction>
    <junction id="tropicana_east" type="dead_end" x="250.00" y="450.00" incLanes="tropicana_east_out_0 tropicana_east_out_1 tropicana_east_out_2" intLanes="" shape="250.00,450.00 250.00,441.60 250.00,450.00"/>
    <junction id="tropicana_nbp" type="priority" x="7.80" y="370.00" incLanes="nb_south_0 nb_south_1 nb_south_2 nb_south_3" intLanes=":tropicana_nbp_0_0 :tropicana_nbp_0_1 :tropicana_nbp_0_2 :tropicana_nbp_0_3" shape="-0.20,374.00 15.60,374.00 15.60,366.00 3.00,366.00 2.17,369.03 0.63,370.97 0.04,372.21">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="tropicana_sbp" type="priority" x="-7.80" y="530.00" incLanes="sb_harmon_tropicana_0 sb_harmon_tropicana_1 sb_harmon_tropicana_2 sb_harmon_tropicana_3" intLanes=":tropicana_sbp_0_0 :tropicana_sbp_0_1 :tropicana_sbp_0_2 :tropicana_sbp_0_3" shape="-15.60,534.00 -3.00,534.00 -2.17,530.97 -0.63,529.03 -0.04,527.79 0.20,526.00 -15.60,526.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="tropicana_west" type="dead_end" x="-250.00" y="450.00" incLanes="tropicana_west_out_0 tropicana_west_out_1 tropicana_west_out_2" intLanes="" shape="-250.00,450.00 -250.00,458.40 -250.00,450.00"/>

    <junction id=":flamingo_18_0" type="internal" x="-21.60" y="1605.33" incLanes=":flamingo_0_0" intLanes=":flamingo_6_0 :flamingo_6_1 :flamingo_13_0 :flamingo_c0_0 :flamingo_c5_0"/>
    <junction id=":flamingo_19_0" type="internal" x="2.02" y="1607.51" incLanes=":flamingo_4_0 nb_flamingo_pocket_1 nb_flamingo_pocket_2 nb_flamingo_pocket_3" intLanes=":flamingo_6_0 :flamingo_6_1 :flamingo_8_0 :flamingo_9_0 :flamingo_10_0 :flamingo_10_1 :flamingo_10_2 :flamingo_15_0 :flamingo_15_1 :flamingo_17_0 :flamingo_c0_0 :flamingo_c2_0"/>
    <junction id=":flamingo_20_0" type="internal" x="11.61" y="1614.40" incLanes=":flamingo_5_0" intLanes=":flamingo_10_0 :flamingo_10_1 :flamingo_10_2 :flamingo_17_0 :flamingo_c1_0 :flamingo_c2_0"/>
    <junction id=":flamingo_21_0" type="internal" x="18.16" y="1600.90" incLanes=":flamingo_8_0 flamingo_west_in_1 flamingo_west_in_2" intLanes=":flamingo_1_0 :flamingo_1_1 :flamingo_1_2 :flamingo_4_0 :flamingo_10_0 :flamingo_10_1 :flamingo_10_2 :flamingo_13_0 :flamingo_14_0 :flamingo_15_0 :flamingo_15_1 :flamingo_c2_0 :flamingo_c4_0"/>
    <junction id=":flamingo_22_0" type="internal" x="21.60" y="1594.67" incLanes=":flamingo_9_0" intLanes=":flamingo_4_0 :flamingo_15_0 :flamingo_15_1 :flamingo_c2_0 :flamingo_c3_0"/>
    <junction id=":flamingo_23_0" type="internal" x="-2.02" y="1592.49" incLanes=":flamingo_13_0 sb_flamingo_pocket_1 sb_flamingo_pocket_2 sb_flamingo_pocket_3" intLanes=":flamingo_0_0 :flamingo_1_0 :flamingo_1_1 :flamingo_1_2 :flamingo_6_0 :flamingo_6_1 :flamingo_8_0 :flamingo_15_0 :flamingo_15_1 :flamingo_17_0 :flamingo_c3_0 :flamingo_c5_0"/>
    <junction id=":flamingo_24_0" type="internal" x="-11.61" y="1585.60" incLanes=":flamingo_14_0" intLanes=":flamingo_1_0 :flamingo_1_1 :flamingo_1_2 :flamingo_8_0 :flamingo_c4_0 :flamingo_c5_0"/>
    <junction id=":flamingo_25_0" type="internal" x="-18.16" y="1599.10" incLanes=":flamingo_17_0 flamingo_east_in_1 flamingo_east_in_2" intLanes=":flamingo_1_0 :flamingo_1_1 :flamingo_1_2 :flamingo_4_0 :flamingo_5_0 :flamingo_6_0 :flamingo_6_1 :flamingo_10_0 :flamingo_10_1 :flamingo_10_2 :flamingo_13_0 :flamingo_c1_0 :flamingo_c5_0"/>
    <junction id=":harmon_18_0" type="internal" x="-21.60" y="1005.33" incLanes=":harmon_0_0" intLanes=":harmon_6_0 :harmon_6_1 :harmon_13_0 :harmon_c0_0 :harmon_c5_0"/>
    <junction id=":harmon_19_0" type="internal" x="2.02" y="1007.51" incLanes=":harmon_4_0 nb_harmon_pocket_1 nb_harmon_pocket_2 nb_harmon_pocket_3" intLanes=":harmon_6_0 :harmon_6_1 :harmon_8_0 :harmon_9_0 :harmon_10_0 :harmon_10_1 :harmon_10_2 :harmon_15_0 :harmon_15_1 :harmon_17_0 :harmon_c0_0 :harmon_c2_0"/>
    <junction id=":harmon_20_0" type="internal" x="11.61" y="1014.40" incLanes=":harmon_5_0" intLanes=":harmon_10_0 :harmon_10_1 :harmon_10_2 :harmon_17_0 :harmon_c1_0 :harmon_c2_0"/>
    <junction id=":harmon_21_0" type="internal" x="18.16" y="1000.90" incLanes=":harmon_8_0 harmon_west_in_1 harmon_west_in_2" intLanes=":harmon_1_0 :harmon_1_1 :harmon_1_2 :harmon_4_0 :harmon_10_0 :harmon_10_1 :harmon_10_2 :harmon_13_0 :harmon_14_0 :harmon_15_0 :harmon_15_1 :harmon_c2_0 :harmon_c4_0"/>
    <junction id=":harmon_22_0" type="internal" x="21.60" y="994.67" incLanes=":harmon_9_0" intLanes=":harmon_4_0 :harmon_15_0 :harmon_15_1 :harmon_c2_0 :harmon_c3_0"/>
    <junction id=":harmon_23_0" type="internal" x="-2.02" y="992.49" incLanes=":harmon_13_0 sb_harmon_pocket_1 sb_harmon_pocket_2 sb_harmon_pocket_3" intLanes=":harmon_0_0 :harmon_1_0 :harmon_1_1 :harmon_1_2 :harmon_6_0 :harmon_6_1 :harmon_8_0 :harmon_15_0 :harmon_15_1 :harmon_17_0 :harmon_c3_0 :harmon_c5_0"/>
    <junction id=":harmon_24_0" type="internal" x="-11.61" y="985.60" incLanes=":harmon_14_0" intLanes=":harmon_1_0 :harmon_1_1 :harmon_1_2 :harmon_8_0 :harmon_c4_0 :harmon_c5_0"/>
    <junction id=":harmon_25_0" type="internal" x="-18.16" y="999.10" incLanes=":harmon_17_0 harmon_east_in_1 harmon_east_in_2" intLanes=":harmon_1_0 :harmon_1_1 :harmon_1_2 :harmon_4_0 :harmon_5_0 :harmon_6_0 :harmon_6_1 :harmon_10_0 :harmon_10_1 :harmon_10_2 :harmon_13_0 :harmon_c1_0 :harmon_c5_0"/>
    <junction id=":hotelE_in_4_0" type="internal" x="13.90" y="620.08" incLanes=":hotelE_in_0_0" intLanes=":hotelE_in_c0_0"/>
    <junction id=":hotelW_in_4_0" type="internal" x="-13.90" y="1429.92" incLanes=":hotelW_in_0_0" intLanes=":hotelW_in_c0_0"/>
    <junction id=":sands_18_0" type="internal" x="-21.60" y="2155.33" incLanes=":sands_0_0" intLanes=":sands_6_0 :sands_6_1 :sands_13_0 :sands_c0_0 :sands_c5_0"/>
    <junction id=":sands_19_0" type="internal" x="2.02" y="2157.51" incLanes=":sands_4_0 nb_sands_pocket_1 nb_sands_pocket_2 nb_sands_pocket_3" intLanes=":sands_6_0 :sands_6_1 :sands_8_0 :sands_9_0 :sands_10_0 :sands_10_1 :sands_10_2 :sands_15_0 :sands_15_1 :sands_17_0 :sands_c0_0 :sands_c2_0"/>
    <junction id=":sands_20_0" type="internal" x="11.61" y="2164.40" incLanes=":sands_5_0" intLanes=":sands_10_0 :sands_10_1 :sands_10_2 :sands_17_0 :sands_c1_0 :sands_c2_0"/>
    <junction id=":sands_21_0" type="internal" x="18.16" y="2150.90" incLanes=":sands_8_0 sands_west_in_1 sands_west_in_2" intLanes=":sands_1_0 :sands_1_1 :sands_1_2 :sands_4_0 :sands_10_0 :sands_10_1 :sands_10_2 :sands_13_0 :sands_14_0 :sands_15_0 :sands_15_1 :sands_c2_0 :sands_c4_0"/>
    <junction id=":sands_22_0" type="internal" x="21.60" y="2144.67" incLanes=":sands_9_0" intLanes=":sands_4_0 :sands_15_0 :sands_15_1 :sands_c2_0 :sands_c3_0"/>
    <junction id=":sands_23_0" type="internal" x="-2.02" y="2142.49" incLanes=":sands_13_0 sb_sands_pocket_1 sb_sands_pocket_2 sb_sands_pocket_3" intLanes=":sands_0_0 :sands_1_0 :sands_1_1 :sands_1_2 :sands_6_0 :sands_6_1 :sands_8_0 :sands_15_0 :sands_15_1 :sands_17_0 :sands_c3_0 :sands_c5_0"/>
    <junction id=":sands_24_0" type="internal" x="-11.61" y="2135.60" incLanes=":sands_14_0" intLanes=":sands_1_0 :sands_1_1 :sands_1_2 :sands_8_0 :sands_c4_0 :sands_c5_0"/>
    <junction id=":sands_25_0" type="internal" x="-18.16" y="2149.10" incLanes=":sands_17_0 sands_east_in_1 sands_east_in_2" intLanes=":sands_1_0 :sands_1_1 :sands_1_2 :sands_4_0 :sands_5_0 :sands_6_0 :sands_6_1 :sands_10_0 :sands_10_1 :sands_10_2 :sands_13_0 :sands_c1_0 :sands_c5_0"/>
    <junction id=":tropicana_18_0" type="internal" x="-21.60" y="455.33" incLanes=":tropicana_0_0" intLanes=":tropicana_6_0 :tropicana_6_1 :tropicana_13_0 :tropicana_c0_0 :tropicana_c5_0"/>
    <junction id=":tropicana_19_0" type="internal" x="2.02" y="457.51" incLanes=":tropicana_4_0 nb_tropicana_pocket_1 nb_tropicana_pocket_2 nb_tropicana_pocket_3" intLanes=":tropicana_6_0 :tropicana_6_1 :tropicana_8_0 :tropicana_9_0 :tropicana_10_0 :tropicana_10_1 :tropicana_10_2 :tropicana_15_0 :tropicana_15_1 :tropicana_17_0 :tropicana_c0_0 :tropicana_c2_0"/>
    <junction id=":tropicana_20_0" type="internal" x="11.61" y="464.40" incLanes=":tropicana_5_0" intLanes=":tropicana_10_0 :tropicana_10_1 :tropicana_10_2 :tropicana_17_0 :tropicana_c1_0 :tropicana_c2_0"/>
    <junction id=":tropicana_21_0" type="internal" x="18.16" y="450.90" incLanes=":tropicana_8_0 tropicana_west_in_1 tropicana_west_in_2" intLanes=":tropicana_1_0 :tropicana_1_1 :tropicana_1_2 :tropicana_4_0 :tropicana_10_0 :tropicana_10_1 :tropicana_10_2 :tropicana_13_0 :tropicana_14_0 :tropicana_15_0 :tropicana_15_1 :tropicana_c2_0 :tropicana_c4_0"/>
    <junction id=":tropicana_22_0" type="internal" x="21.60" y="444.67" incLanes=":tropicana_9_0" intLanes=":tropicana_4_0 :tropicana_15_0 :tropicana_15_1 :tropicana_c2_0 :tropicana_c3_0"/>
    <junction id=":tropicana_23_0" type="internal" x="-2.02" y="442.49" incLanes=":tropicana_13_0 sb_tropicana_pocket_1 sb_tropicana_pocket_2 sb_tropicana_pocket_3" intLanes=":tropicana_0_0 :tropicana_1_0 :tropicana_1_1 :tropicana_1_2 :tropicana_6_0 :tropicana_6_1 :tropicana_8_0 :tropicana_15_0 :tropicana_15_1 :tropicana_17_0 :tropicana_c3_0 :tropicana_c5_0"/>
    <junction id=":tropicana_24_0" type="internal" x="-11.61" y="435.60" incLanes=":tropicana_14_0" intLanes=":tropicana_1_0 :tropicana_1_1 :tropicana_1_2 :tropicana_8_0 :tropicana_c4_0 :tropicana_c5_0"/>
    <junction id=":tropicana_25_0" type="internal" x="-18.16" y="449.10" incLanes=":tropicana_17_0 tropicana_east_in_1 tropicana_east_in_2" intLanes=":tropicana_1_0 :tropicana_1_1 :tropicana_1_2 :tropicana_4_0 :tropicana_5_0 :tropicana_6_0 :tropicana_6_1 :tropicana_10_0 :tropicana_10_1 :tropicana_10_2 :tropicana_13_0 :tropicana_c1_0 :tropicana_c5_0"/>

    <connection from="flamingo_east_in" to="nb_flamingo_sands" fromLane="1" toLane="1" via=":flamingo_5_0" tl="flamingo" linkIndex="5" dir="r" state="o"/>
    <connection from="flamingo_east_in" to="flamingo_west_out" fromLane="1" toLane="1" via=":flamingo_6_0" tl="flamingo" linkIndex="6" dir="s" state="o"/>
    <connection from="flamingo_east_in" to="flamingo_west_out" fromLane="2" toLane="2" via=":flamingo_6_1" tl="flamingo" linkIndex="7" dir="s" state="o"/>
    <connection from="flamingo_east_in" to="sb_flamingo_hotelW" fromLane="2" toLane="3" via=":flamingo_8_0" tl="flamingo" linkIndex="8" dir="l" state="o"/>
    <connection from="flamingo_west_in" to="sb_flamingo_hotelW" fromLane="1" toLane="1" via=":flamingo_14_0" tl="flamingo" linkIndex="14" dir="r" state="o"/>
    <connection from="flamingo_west_in" to="flamingo_east_out" fromLane="1" toLane="1" via=":flamingo_15_0" tl="flamingo" linkIndex="15" dir="s" state="o"/>
    <connection from="flamingo_west_in" to="flamingo_east_out" fromLane="2" toLane="2" via=":flamingo_15_1" tl="flamingo" linkIndex="16" dir="s" state="o"/>
    <connection from="flamingo_west_in" to="nb_flamingo_sands" fromLane="2" toLane="3" via=":flamingo_17_0" tl="flamingo" linkIndex="17" dir="l" state="o"/>
    <connection from="harmon_east_in" to="nb_harmon_mid" fromLane="1" toLane="1" via=":harmon_5_0" tl="harmon" linkIndex="5" dir="r" state="o"/>
    <connection from="harmon_east_in" to="harmon_west_out" fromLane="1" toLane="1" via=":harmon_6_0" tl="harmon" linkIndex="6" dir="s" state="o"/>
    <connection from="harmon_east_in" to="harmon_west_out" fromLane="2" toLane="2" via=":harmon_6_1" tl="harmon" linkIndex="7" dir="s" state="o"/>
    <connection from="harmon_east_in" to="sb_harmon_tropicana" fromLane="2" toLane="3" via=":harmon_8_0" tl="harmon" linkIndex="8" dir="l" state="o"/>
    <connection from="harmon_west_in" to="sb_harmon_tropicana" fromLane="1" toLane="1" via=":harmon_14_0" tl="harmon" linkIndex="14" dir="r" state="o"/>
    <connection from="harmon_west_in" to="harmon_east_out" fromLane="1" toLane="1" via=":harmon_15_0" tl="harmon" linkIndex="15" dir="s" state="o"/>
    <connection from="harmon_west_in" to="harmon_east_out" fromLane="2" toLane="2" via=":harmon_15_1" tl="harmon" linkIndex="16" dir="s" state="o"/>
    <connection from="harmon_west_in" to="nb_harmon_mid" fromLane="2" toLane="3" via=":harmon_17_0" tl="harmon" linkIndex="17" dir="l" state="o"/>
    <connection from="hotelE_entry" to="hotelE_porte" fromLane="0" toLane="0" via=":hotelE_a_0_0" dir="l" state="M"/>
    <connection from="hotelE_exit" to="nb_hotelE_harmon" fromLane="0" toLane="1" via=":hotelE_out_0_0" dir="r" state="m"/>
    <connection from="hotelE_porte" to="hotelE_exit" fromLane="0" toLane="0" via=":hotelE_b_0_0" dir="l" state="M"/>
    <connection from="hotelW_entry" to="hotelW_porte" fromLane="0" toLane="0" via=":hotelW_a_0_0" dir="l" state="M"/>
    <connection from="hotelW_exit" to="sb_hotelW_mid" fromLane="0" toLane="1" via=":hotelW_out_3_0" dir="r" state="m"/>
    <connection from="hotelW_porte" to="hotelW_exit" fromLane="0" toLane="0" via=":hotelW_b_0_0" dir="l" state="M"/>
    <connection from="nb_flamingo_pocket" to="flamingo_east_out" fromLane="1" toLane="1" via=":flamingo_9_0" tl="flamingo" linkIndex="9" dir="r" state="o"/>
    <connection from="nb_flamingo_pocket" to="nb_flamingo_sands" fromLane="1" toLane="1" via=":flamingo_10_0" tl="flamingo" linkIndex="10" dir="s" state="o"/>
    <connection from="nb_flamingo_pocket" to="nb_flamingo_sands" fromLane="2" toLane="2" via=":flamingo_10_1" tl="flamingo" linkIndex="11" dir="s" state="o"/>
    <connection from="nb_flamingo_pocket" to="nb_flamingo_sands" fromLane="3" toLane="3" via=":flamingo_10_2" tl="flamingo" linkIndex="12" dir="s" state="o"/>
    <connection from="nb_flamingo_pocket" to="flamingo_west_out" fromLane="4" toLane="2" via=":flamingo_13_0" tl="flamingo" linkIndex="13" dir="l" state="o"/>
    <connection from="nb_flamingo_sands" to="nb_sands_pocket" fromLane="1" toLane="1" via=":sands_nbp_0_0" dir="s" state="M"/>
    <connection from="nb_flamingo_sands" to="nb_sands_pocket" fromLane="2" toLane="2" via=":sands_nbp_0_1" dir="s" state="M"/>
    <connection from="nb_flamingo_sands" to="nb_sands_pocket" fromLane="3" toLane="3" via=":sands_nbp_0_2" dir="s" state="M"/>
    <connection from="nb_flamingo_sands" to="nb_sands_pocket" fromLane="3" toLane="4" via=":sands_nbp_0_3" dir="s" state="M"/>
    <connection from="nb_harmon_mid" to="nb_mid_flamingo" fromLane="1" toLane="1" via=":midblock_3_0" dir="s" state="m"/>
    <connection from="nb_harmon_mid" to="nb_mid_flamingo" fromLane="2" toLane="2" via=":midblock_3_1" dir="s" state="m"/>
    <connection from="nb_harmon_mid" to="nb_mid_flamingo" fromLane="3" toLane="3" via=":midblock_3_2" dir="s" state="m"/>
    <connection from="nb_harmon_pocket" to="harmon_east_out" fromLane="1" toLane="1" via=":harmon_9_0" tl="harmon" linkIndex="9" dir="r" state="o"/>
    <connection from="nb_harmon_pocket" to="nb_harmon_mid" fromLane="1" toLane="1" via=":harmon_10_0" tl="harmon" linkIndex="10" dir="s" state="o"/>
    <connection from="nb_harmon_pocket" to="nb_harmon_mid" fromLane="2" toLane="2" via=":harmon_10_1" tl="harmon" linkIndex="11" dir="s" state="o"/>
    <connection from="nb_harmon_pocket" to="nb_harmon_mid" fromLane="3" toLane="3" via=":harmon_10_2" tl="harmon" linkIndex="12" dir="s" state="o"/>
    <connection from="nb_harmon_pocket" to="harmon_west_out" fromLane="4" toLane="2" via=":harmon_13_0" tl="harmon" linkIndex="13" dir="l" state="o"/>
    <connection from="nb_hotelE" to="nb_hotelE_harmon" fromLane="1" toLane="1" via=":hotelE_out_1_0" dir="s" state="M"/>
    <connection from="nb_hotelE" to="nb_hotelE_harmon" fromLane="2" toLane="2" via=":hotelE_out_1_1" dir="s" state="M"/>
    <connection from="nb_hotelE" to="nb_hotelE_harmon" fromLane="3" toLane="3" via=":hotelE_out_1_2" dir="s" state="M"/>
    <connection from="nb_hotelE_harmon" to="nb_harmon_pocket" fromLane="1" toLane="1" via=":harmon_nbp_0_0" dir="s" state="M"/>
    <connection from="nb_hotelE_harmon" to="nb_harmon_pocket" fromLane="2" toLane="2" via=":harmon_nbp_0_1" dir="s" state="M"/>
    <connection from="nb_hotelE_harmon" to="nb_harmon_pocket" fromLane="3" toLane="3" via=":harmon_nbp_0_2" dir="s" state="M"/>
    <connection from="nb_hotelE_harmon" to="nb_harmon_pocket" fromLane="3" toLane="4" via=":harmon_nbp_0_3" dir="s" state="M"/>
    <connection from="nb_mid_flamingo" to="nb_flamingo_pocket" fromLane="1" toLane="1" via=":flamingo_nbp_0_0" dir="s" state="M"/>
    <connection from="nb_mid_flamingo" to="nb_flamingo_pocket" fromLane="2" toLane="2" via=":flamingo_nbp_0_1" dir="s" state="M"/>
    <connection from="nb_mid_flamingo" to="nb_flamingo_pocket" fromLane="3" toLane="3" via=":flamingo_nbp_0_2" dir="s" state="M"/>
    <connection from="nb_mid_flamingo" to="nb_flamingo_pocket" fromLane="3" toLane="4" via=":flamingo_nbp_0_3" dir="s" state="M"/>
    <connection from="nb_north" to="uturn_north" fromLane="3" toLane="0" via=":nb_end_0_0" dir="s" state="M"/>
    <connection from="nb_sands_pocket" to="sands_east_out" fromLane="1" toLane="1" via=":sands_9_0" tl="sands" linkIndex="9" dir="r" state="o"/>
    <connection from="nb_sands_pocket" to="nb_north" fromLane="1" toLane="1" via=":sands_10_0" tl="sands" linkIndex="10" dir="s" state="o"/>
    <connection from="nb_sands_pocket" to="nb_north" fromLane="2" toLane="2" via=":sands_10_1" tl="sands" linkIndex="11" dir="s" state="o"/>
    <connection from="nb_sands_pocket" to="nb_north" fromLane="3" toLane="3" via=":sands_10_2" tl="sands" linkIndex="12" dir="s" state="o"/>
    <connection from="nb_sands_pocket" to="sands_west_out" fromLane="4" toLane="2" via=":sands_13_0" tl="sands" linkIndex="13" dir="l" state="o"/>
    <connection from="nb_south" to="nb_tropicana_pocket" fromLane="1" toLane="1" via=":tropicana_nbp_0_0" dir="s" state="M"/>
    <connection from="nb_south" to="nb_tropicana_pocket" fromLane="2" toLane="2" via=":tropicana_nbp_0_1" dir="s" state="M"/>
    <connection from="nb_south" to="nb_tropicana_pocket" fromLane="3" toLane="3" via=":tropicana_nbp_0_2" dir="s" state="M"/>
    <connection from="nb_south" to="nb_tropicana_pocket" fromLane="3" toLane="4" via=":tropicana_nbp_0_3" dir="s" state="M"/>
    <connection from="nb_tropicana_hotelE" to="hotelE_entry" fromLane="1" toLane="0" via=":hotelE_in_0_0" dir="r" state="m"/>
    <connection from="nb_tropicana_hotelE" to="nb_hotelE" fromLane="1" toLane="1" via=":hotelE_in_1_0" dir="s" state="M"/>
    <connection from="nb_tropicana_hotelE" to="nb_hotelE" fromLane="2" toLane="2" via=":hotelE_in_1_1" dir="s" state="M"/>
    <connection from="nb_tropicana_hotelE" to="nb_hotelE" fromLane="3" toLane="3" via=":hotelE_in_1_2" dir="s" state="M"/>
    <connection from="nb_tropicana_pocket" to="tropicana_east_out" fromLane="1" toLane="1" via=":tropicana_9_0" tl="tropicana" linkIndex="9" dir="r" state="o"/>
    <connection from="nb_tropicana_pocket" to="nb_tropicana_hotelE" fromLane="1" toLane="1" via=":tropicana_10_0" tl="tropicana" linkIndex="10" dir="s" state="o"/>
    <connection from="nb_tropicana_pocket" to="nb_tropicana_hotelE" fromLane="2" toLane="2" via=":tropicana_10_1" tl="tropicana" linkIndex="11" dir="s" state="o"/>
    <connection from="nb_tropicana_pocket" to="nb_tropicana_hotelE" fromLane="3" toLane="3" via=":tropicana_10_2" tl="tropicana" linkIndex="12" dir="s" state="o"/>
    <connection from="nb_tropicana_pocket" to="tropicana_west_out" fromLane="4" toLane="2" via=":tropicana_13_0" tl="tropicana" linkIndex="13" dir="l" state="o"/>
    <connection from="sands_east_in" to="nb_north" fromLane="1" toLane="1" via=":sands_5_0" tl="sands" linkIndex="5" dir="r" state="o"/>
    <connection from="sands_east_in" to="sands_west_out" fromLane="1" toLane="1" via=":sands_6_0" tl="sands" linkIndex="6" dir="s" state="o"/>
    <connection from="sands_east_in" to="sands_west_out" fromLane="2" toLane="2" via=":sands_6_1" tl="sands" linkIndex="7" dir="s" state="o"/>
    <connection from="sands_east_in" to="sb_sands_flamingo" fromLane="2" toLane="3" via=":sands_8_0" tl="sands" linkIndex="8" dir="l" state="o"/>
    <connection from="sands_west_in" to="sb_sands_flamingo" fromLane="1" toLane="1" via=":sands_14_0" tl="sands" linkIndex="14" dir="r" state="o"/>
    <connection from="sands_west_in" to="sands_east_out" fromLane="1" toLane="1" via=":sands_15_0" tl="sands" linkIndex="15" dir="s" state="o"/>
    <connection from="sands_west_in" to="sands_east_out" fromLane="2" toLane="2" via=":sands_15_1" tl="sands" linkIndex="16" dir="s" state="o"/>
    <connection from="sands_west_in" to="nb_north" fromLane="2" toLane="3" via=":sands_17_0" tl="sands" linkIndex="17" dir="l" state="o"/>
    <connection from="sb_flamingo_hotelW" to="hotelW_entry" fromLane="1" toLane="0" via=":hotelW_in_0_0" dir="r" state="m"/>
    <connection from="sb_flamingo_hotelW" to="sb_hotelW" fromLane="1" toLane="1" via=":hotelW_in_1_0" dir="s" state="M"/>
    <connection from="sb_flamingo_hotelW" to="sb_hotelW" fromLane="2" toLane="2" via=":hotelW_in_1_1" dir="s" state="M"/>
    <connection from="sb_flamingo_hotelW" to="sb_hotelW" fromLane="3" toLane="3" via=":hotelW_in_1_2" dir="s" state="M"/>
    <connection from="sb_flamingo_pocket" to="flamingo_west_out" fromLane="1" toLane="1" via=":flamingo_0_0" tl="flamingo" linkIndex="0" dir="r" state="o"/>
    <connection from="sb_flamingo_pocket" to="sb_flamingo_hotelW" fromLane="1" toLane="1" via=":flamingo_1_0" tl="flamingo" linkIndex="1" dir="s" state="o"/>
    <connection from="sb_flamingo_pocket" to="sb_flamingo_hotelW" fromLane="2" toLane="2" via=":flamingo_1_1" tl="flamingo" linkIndex="2" dir="s" state="o"/>
    <connection from="sb_flamingo_pocket" to="sb_flamingo_hotelW" fromLane="3" toLane="3" via=":flamingo_1_2" tl="flamingo" linkIndex="3" dir="s" state="o"/>
    <connection from="sb_flamingo_pocket" to="flamingo_east_out" fromLane="4" toLane="2" via=":flamingo_4_0" tl="flamingo" linkIndex="4" dir="l" state="o"/>
    <connection from="sb_harmon_pocket" to="harmon_west_out" fromLane="1" toLane="1" via=":harmon_0_0" tl="harmon" linkIndex="0" dir="r" state="o"/>
    <connection from="sb_harmon_pocket" to="sb_harmon_tropicana" fromLane="1" toLane="1" via=":harmon_1_0" tl="harmon" linkIndex="1" dir="s" state="o"/>
    <connection from="sb_harmon_pocket" to="sb_harmon_tropicana" fromLane="2" toLane="2" via=":harmon_1_1" tl="harmon" linkIndex="2" dir="s" state="o"/>
    <connection from="sb_harmon_pocket" to="sb_harmon_tropicana" fromLane="3" toLane="3" via=":harmon_1_2" tl="harmon" linkIndex="3" dir="s" state="o"/>
    <connection from="sb_harmon_pocket" to="harmon_east_out" fromLane="4" toLane="2" via=":harmon_4_0" tl="harmon" linkIndex="4" dir="l" state="o"/>
    <connection from="sb_harmon_tropicana" to="sb_tropicana_pocket" fromLane="1" toLane="1" via=":tropicana_sbp_0_0" dir="s" state="M"/>
    <connection from="sb_harmon_tropicana" to="sb_tropicana_pocket" fromLane="2" toLane="2" via=":tropicana_sbp_0_1" dir="s" state="M"/>
    <connection from="sb_harmon_tropicana" to="sb_tropicana_pocket" fromLane="3" toLane="3" via=":tropicana_sbp_0_2" dir="s" state="M"/>
    <connection from="sb_harmon_tropicana" to="sb_tropicana_pocket" fromLane="3" toLane="4" via=":tropicana_sbp_0_3" dir="s" state="M"/>
    <connection from="sb_hotelW" to="sb_hotelW_mid" fromLane="1" toLane="1" via=":hotelW_out_0_0" dir="s" state="M"/>
    <connection from="sb_hotelW" to="sb_hotelW_mid" fromLane="2" toLane="2" via=":hotelW_out_0_1" dir="s" state="M"/>
    <connection from="sb_hotelW" to="sb_hotelW_mid" fromLane="3" toLane="3" via=":hotelW_out_0_2" dir="s" state="M"/>
    <connection from="sb_hotelW_mid" to="sb_mid_harmon" fromLane="1" toLane="1" via=":midblock_0_0" dir="s" state="m"/>
    <connection from="sb_hotelW_mid" to="sb_mid_harmon" fromLane="2" toLane="2" via=":midblock_0_1" dir="s" state="m"/>
    <connection from="sb_hotelW_mid" to="sb_mid_harmon" fromLane="3" toLane="3" via=":midblock_0_2" dir="s" state="m"/>
    <connection from="sb_mid_harmon" to="sb_harmon_pocket" fromLane="1" toLane="1" via=":harmon_sbp_0_0" dir="s" state="M"/>
    <connection from="sb_mid_harmon" to="sb_harmon_pocket" fromLane="2" toLane="2" via=":harmon_sbp_0_1" dir="s" state="M"/>
    <connection from="sb_mid_harmon" to="sb_harmon_pocket" fromLane="3" toLane="3" via=":harmon_sbp_0_2" dir="s" state="M"/>
    <connection from="sb_mid_harmon" to="sb_harmon_pocket" fromLane="3" toLane="4" via=":harmon_sbp_0_3" dir="s" state="M"/>
    <connection from="sb_north" to="sb_sands_pocket" fromLane="1" toLane="1" via=":sands_sbp_0_0" dir="s" state="M"/>
    <connection from="sb_north" to="sb_sands_pocket" fromLane="2" toLane="2" via=":sands_sbp_0_1" dir="s" state="M"/>
    <connection from="sb_north" to="sb_sands_pocket" fromLane="3" toLane="3" via=":sands_sbp_0_2" dir="s" state="M"/>
    <connection from="sb_north" to="sb_sands_pocket" fromLane="3" toLane="4" via=":sands_sbp_0_3" dir="s" state="M"/>
    <connection from="sb_sands_flamingo" to="sb_flamingo_pocket" fromLane="1" toLane="1" via=":flamingo_sbp_0_0" dir="s" state="M"/>
    <connection from="sb_sands_flamingo" to="sb_flamingo_pocket" fromLane="2" toLane="2" via=":flamingo_sbp_0_1" dir="s" state="M"/>
    <connection from="sb_sands_flamingo" to="sb_flamingo_pocket" fromLane="3" toLane="3" via=":flamingo_sbp_0_2" dir="s" state="M"/>
    <connection from="sb_sands_flamingo" to="sb_flamingo_pocket" fromLane="3" toLane="4" via=":flamingo_sbp_0_3" dir="s" state="M"/>
    <connection from="sb_sands_pocket" to="sands_west_out" fromLane="1" toLane="1" via=":sands_0_0" tl="sands" linkIndex="0" dir="r" state="o"/>
    <connection from="sb_sands_pocket" to="sb_sands_flamingo" fromLane="1" toLane="1" via=":sands_1_0" tl="sands" linkIndex="1" dir="s" state="o"/>
    <connection from="sb_sands_pocket" to="sb_sands_flamingo" fromLane="2" toLane="2" via=":sands_1_1" tl="sands" linkIndex="2" dir="s" state="o"/>
    <connection from="sb_sands_pocket" to="sb_sands_flamingo" fromLane="3" toLane="3" via=":sands_1_2" tl="sands" linkIndex="3" dir="s" state="o"/>
    <connection from="sb_sands_pocket" to="sands_east_out" fromLane="4" toLane="2" via=":sands_4_0" tl="sands" linkIndex="4" dir="l" state="o"/>
    <connection from="sb_south" to="uturn_south" fromLane="3" toLane="0" via=":sb_end_0_0" dir="s" state="M"/>
    <connection from="sb_tropicana_pocket" to="tropicana_west_out" fromLane="1" toLane="1" via=":tropicana_0_0" tl="tropicana" linkIndex="0" dir="r" state="o"/>
    <connection from="sb_tropicana_pocket" to="sb_south" fromLane="1" toLane="1" via=":tropicana_1_0" tl="tropicana" linkIndex="1" dir="s" state="o"/>
    <connection from="sb_tropicana_pocket" to="sb_south" fromLane="2" toLane="2" via=":tropicana_1_1" tl="tropicana" linkIndex="2" dir="s" state="o"/>
    <connection from="sb_tropicana_pocket" to="sb_south" fromLane="3" toLane="3" via=":tropicana_1_2" tl="tropicana" linkIndex="3" dir="s" state="o"/>
    <connection from="sb_tropicana_pocket" to="tropicana_east_out" fromLane="4" toLane="2" via=":tropicana_4_0" tl="tropicana" linkIndex="4" dir="l" state="o"/>
    <connection from="tropicana_east_in" to="nb_tropicana_hotelE" fromLane="1" toLane="1" via=":tropicana_5_0" tl="tropicana" linkIndex="5" dir="r" state="o"/>
    <connection from="tropicana_east_in" to="tropicana_west_out" fromLane="1" toLane="1" via=":tropicana_6_0" tl="tropicana" linkIndex="6" dir="s" state="o"/>
    <connection from="tropicana_east_in" to="tropicana_west_out" fromLane="2" toLane="2" via=":tropicana_6_1" tl="tropicana" linkIndex="7" dir="s" state="o"/>
    <connection from="tropicana_east_in" to="sb_south" fromLane="2" toLane="3" via=":tropicana_8_0" tl="tropicana" linkIndex="8" dir="l" state="o"/>
    <connection from="tropicana_west_in" to="sb_south" fromLane="1" toLane="1" via=":tropicana_14_0" tl="tropicana" linkIndex="14" dir="r" state="o"/>
    <connection from="tropicana_west_in" to="tropicana_east_out" fromLane="1" toLane="1" via=":tropicana_15_0" tl="tropicana" linkIndex="15" dir="s" state="o"/>
    <connection from="tropicana_west_in" to="tropicana_east_out" fromLane="2" toLane="2" via=":tropicana_15_1" tl="tropicana" linkIndex="16" dir="s" state="o"/>
    <connection from="tropicana_west_in" to="nb_tropicana_hotelE" fromLane="2" toLane="3" via=":tropicana_17_0" tl="tropicana" linkIndex="17" dir="l" state="o"/>
    <connection from="uturn_north" to="sb_north" fromLane="0" toLane="3" via=":sb_start_0_0" dir="s" state="M"/>
    <connection from="uturn_south" to="nb_south" fromLane="0" toLane="3" via=":nb_start_0_0" dir="s" state="M"/>

    <connection from=":flamingo_0" to="flamingo_west_out" fromLane="0" toLane="1" via=":flamingo_18_0" dir="r" state="m"/>
    <connection from=":flamingo_18" to="flamingo_west_out" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":flamingo_1" to="sb_flamingo_hotelW" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":flamingo_1" to="sb_flamingo_hotelW" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":flamingo_1" to="sb_flamingo_hotelW" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":flamingo_4" to="flamingo_east_out" fromLane="0" toLane="2" via=":flamingo_19_0" dir="l" state="m"/>
    <connection from=":flamingo_19" to="flamingo_east_out" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":flamingo_5" to="nb_flamingo_sands" fromLane="0" toLane="1" via=":flamingo_20_0" dir="r" state="m"/>
    <connection from=":flamingo_20" to="nb_flamingo_sands" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":flamingo_6" to="flamingo_west_out" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":flamingo_6" to="flamingo_west_out" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":flamingo_8" to="sb_flamingo_hotelW" fromLane="0" toLane="3" via=":flamingo_21_0" dir="l" state="m"/>
    <connection from=":flamingo_21" to="sb_flamingo_hotelW" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":flamingo_9" to="flamingo_east_out" fromLane="0" toLane="1" via=":flamingo_22_0" dir="r" state="m"/>
    <connection from=":flamingo_22" to="flamingo_east_out" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":flamingo_10" to="nb_flamingo_sands" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":flamingo_10" to="nb_flamingo_sands" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":flamingo_10" to="nb_flamingo_sands" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":flamingo_13" to="flamingo_west_out" fromLane="0" toLane="2" via=":flamingo_23_0" dir="l" state="m"/>
    <connection from=":flamingo_23" to="flamingo_west_out" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":flamingo_14" to="sb_flamingo_hotelW" fromLane="0" toLane="1" via=":flamingo_24_0" dir="r" state="m"/>
    <connection from=":flamingo_24" to="sb_flamingo_hotelW" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":flamingo_15" to="flamingo_east_out" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":flamingo_15" to="flamingo_east_out" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":flamingo_17" to="nb_flamingo_sands" fromLane="0" toLane="3" via=":flamingo_25_0" dir="l" state="m"/>
    <connection from=":flamingo_25" to="nb_flamingo_sands" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":flamingo_nbp_0" to="nb_flamingo_pocket" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":flamingo_nbp_0" to="nb_flamingo_pocket" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":flamingo_nbp_0" to="nb_flamingo_pocket" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":flamingo_nbp_0" to="nb_flamingo_pocket" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":flamingo_sbp_0" to="sb_flamingo_pocket" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":flamingo_sbp_0" to="sb_flamingo_pocket" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":flamingo_sbp_0" to="sb_flamingo_pocket" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":flamingo_sbp_0" to="sb_flamingo_pocket" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":harmon_0" to="harmon_west_out" fromLane="0" toLane="1" via=":harmon_18_0" dir="r" state="m"/>
    <connection from=":harmon_18" to="harmon_west_out" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":harmon_1" to="sb_harmon_tropicana" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":harmon_1" to="sb_harmon_tropicana" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":harmon_1" to="sb_harmon_tropicana" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":harmon_4" to="harmon_east_out" fromLane="0" toLane="2" via=":harmon_19_0" dir="l" state="m"/>
    <connection from=":harmon_19" to="harmon_east_out" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":harmon_5" to="nb_harmon_mid" fromLane="0" toLane="1" via=":harmon_20_0" dir="r" state="m"/>
    <connection from=":harmon_20" to="nb_harmon_mid" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":harmon_6" to="harmon_west_out" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":harmon_6" to="harmon_west_out" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":harmon_8" to="sb_harmon_tropicana" fromLane="0" toLane="3" via=":harmon_21_0" dir="l" state="m"/>
    <connection from=":harmon_21" to="sb_harmon_tropicana" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":harmon_9" to="harmon_east_out" fromLane="0" toLane="1" via=":harmon_22_0" dir="r" state="m"/>
    <connection from=":harmon_22" to="harmon_east_out" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":harmon_10" to="nb_harmon_mid" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":harmon_10" to="nb_harmon_mid" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":harmon_10" to="nb_harmon_mid" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":harmon_13" to="harmon_west_out" fromLane="0" toLane="2" via=":harmon_23_0" dir="l" state="m"/>
    <connection from=":harmon_23" to="harmon_west_out" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":harmon_14" to="sb_harmon_tropicana" fromLane="0" toLane="1" via=":harmon_24_0" dir="r" state="m"/>
    <connection from=":harmon_24" to="sb_harmon_tropicana" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":harmon_15" to="harmon_east_out" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":harmon_15" to="harmon_east_out" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":harmon_17" to="nb_harmon_mid" fromLane="0" toLane="3" via=":harmon_25_0" dir="l" state="m"/>
    <connection from=":harmon_25" to="nb_harmon_mid" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":harmon_nbp_0" to="nb_harmon_pocket" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":harmon_nbp_0" to="nb_harmon_pocket" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":harmon_nbp_0" to="nb_harmon_pocket" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":harmon_nbp_0" to="nb_harmon_pocket" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":harmon_sbp_0" to="sb_harmon_pocket" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":harmon_sbp_0" to="sb_harmon_pocket" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":harmon_sbp_0" to="sb_harmon_pocket" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":harmon_sbp_0" to="sb_harmon_pocket" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":hotelE_a_0" to="hotelE_porte" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hotelE_b_0" to="hotelE_exit" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hotelE_in_0" to="hotelE_entry" fromLane="0" toLane="0" via=":hotelE_in_4_0" dir="r" state="m"/>
    <connection from=":hotelE_in_4" to="hotelE_entry" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":hotelE_in_1" to="nb_hotelE" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":hotelE_in_1" to="nb_hotelE" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":hotelE_in_1" to="nb_hotelE" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":hotelE_out_0" to="nb_hotelE_harmon" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":hotelE_out_1" to="nb_hotelE_harmon" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":hotelE_out_1" to="nb_hotelE_harmon" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":hotelE_out_1" to="nb_hotelE_harmon" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":hotelW_a_0" to="hotelW_porte" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hotelW_b_0" to="hotelW_exit" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hotelW_in_0" to="hotelW_entry" fromLane="0" toLane="0" via=":hotelW_in_4_0" dir="r" state="m"/>
    <connection from=":hotelW_in_4" to="hotelW_entry" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":hotelW_in_1" to="sb_hotelW" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":hotelW_in_1" to="sb_hotelW" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":hotelW_in_1" to="sb_hotelW" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":hotelW_out_0" to="sb_hotelW_mid" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":hotelW_out_0" to="sb_hotelW_mid" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":hotelW_out_0" to="sb_hotelW_mid" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":hotelW_out_3" to="sb_hotelW_mid" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":midblock_0" to="sb_mid_harmon" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":midblock_0" to="sb_mid_harmon" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":midblock_0" to="sb_mid_harmon" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":midblock_3" to="nb_mid_flamingo" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":midblock_3" to="nb_mid_flamingo" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":midblock_3" to="nb_mid_flamingo" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":nb_end_0" to="uturn_north" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nb_start_0" to="nb_south" fromLane="0" toLane="3" dir="s" state="M"/>
    <connection from=":sands_0" to="sands_west_out" fromLane="0" toLane="1" via=":sands_18_0" dir="r" state="m"/>
    <connection from=":sands_18" to="sands_west_out" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":sands_1" to="sb_sands_flamingo" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":sands_1" to="sb_sands_flamingo" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":sands_1" to="sb_sands_flamingo" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":sands_4" to="sands_east_out" fromLane="0" toLane="2" via=":sands_19_0" dir="l" state="m"/>
    <connection from=":sands_19" to="sands_east_out" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":sands_5" to="nb_north" fromLane="0" toLane="1" via=":sands_20_0" dir="r" state="m"/>
    <connection from=":sands_20" to="nb_north" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":sands_6" to="sands_west_out" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":sands_6" to="sands_west_out" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":sands_8" to="sb_sands_flamingo" fromLane="0" toLane="3" via=":sands_21_0" dir="l" state="m"/>
    <connection from=":sands_21" to="sb_sands_flamingo" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":sands_9" to="sands_east_out" fromLane="0" toLane="1" via=":sands_22_0" dir="r" state="m"/>
    <connection from=":sands_22" to="sands_east_out" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":sands_10" to="nb_north" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":sands_10" to="nb_north" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":sands_10" to="nb_north" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":sands_13" to="sands_west_out" fromLane="0" toLane="2" via=":sands_23_0" dir="l" state="m"/>
    <connection from=":sands_23" to="sands_west_out" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":sands_14" to="sb_sands_flamingo" fromLane="0" toLane="1" via=":sands_24_0" dir="r" state="m"/>
    <connection from=":sands_24" to="sb_sands_flamingo" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":sands_15" to="sands_east_out" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":sands_15" to="sands_east_out" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":sands_17" to="nb_north" fromLane="0" toLane="3" via=":sands_25_0" dir="l" state="m"/>
    <connection from=":sands_25" to="nb_north" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":sands_nbp_0" to="nb_sands_pocket" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":sands_nbp_0" to="nb_sands_pocket" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":sands_nbp_0" to="nb_sands_pocket" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":sands_nbp_0" to="nb_sands_pocket" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":sands_sbp_0" to="sb_sands_pocket" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":sands_sbp_0" to="sb_sands_pocket" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":sands_sbp_0" to="sb_sands_pocket" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":sands_sbp_0" to="sb_sands_pocket" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":sb_end_0" to="uturn_south" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sb_start_0" to="sb_north" fromLane="0" toLane="3" dir="s" state="M"/>
    <connection from=":tropicana_0" to="tropicana_west_out" fromLane="0" toLane="1" via=":tropicana_18_0" dir="r" state="m"/>
    <connection from=":tropicana_18" to="tropicana_west_out" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":tropicana_1" to="sb_south" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":tropicana_1" to="sb_south" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":tropicana_1" to="sb_south" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":tropicana_4" to="tropicana_east_out" fromLane="0" toLane="2" via=":tropicana_19_0" dir="l" state="m"/>
    <connection from=":tropicana_19" to="tropicana_east_out" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":tropicana_5" to="nb_tropicana_hotelE" fromLane="0" toLane="1" via=":tropicana_20_0" dir="r" state="m"/>
    <connection from=":tropicana_20" to="nb_tropicana_hotelE" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":tropicana_6" to="tropicana_west_out" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":tropicana_6" to="tropicana_west_out" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":tropicana_8" to="sb_south" fromLane="0" toLane="3" via=":tropicana_21_0" dir="l" state="m"/>
    <connection from=":tropicana_21" to="sb_south" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":tropicana_9" to="tropicana_east_out" fromLane="0" toLane="1" via=":tropicana_22_0" dir="r" state="m"/>
    <connection from=":tropicana_22" to="tropicana_east_out" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":tropicana_10" to="nb_tropicana_hotelE" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":tropicana_10" to="nb_tropicana_hotelE" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":tropicana_10" to="nb_tropicana_hotelE" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":tropicana_13" to="tropicana_west_out" fromLane="0" toLane="2" via=":tropicana_23_0" dir="l" state="m"/>
    <connection from=":tropicana_23" to="tropicana_west_out" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":tropicana_14" to="sb_south" fromLane="0" toLane="1" via=":tropicana_24_0" dir="r" state="m"/>
    <connection from=":tropicana_24" to="sb_south" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":tropicana_15" to="tropicana_east_out" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":tropicana_15" to="tropicana_east_out" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":tropicana_17" to="nb_tropicana_hotelE" fromLane="0" toLane="3" via=":tropicana_25_0" dir="l" state="m"/>
    <connection from=":tropicana_25" to="nb_tropicana_hotelE" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":tropicana_nbp_0" to="nb_tropicana_pocket" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":tropicana_nbp_0" to="nb_tropicana_pocket" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":tropicana_nbp_0" to="nb_tropicana_pocket" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":tropicana_nbp_0" to="nb_tropicana_pocket" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":tropicana_sbp_0" to="sb_tropicana_pocket" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":tropicana_sbp_0" to="sb_tropicana_pocket" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":tropicana_sbp_0" to="sb_tropicana_pocket" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":tropicana_sbp_0" to="sb_tropicana_pocket" fromLane="3" toLane="4" dir="s" state="M"/>

    <connection from=":flamingo_c0" to=":flamingo_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":flamingo_c1" to=":flamingo_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":flamingo_c2" to=":flamingo_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":flamingo_c3" to=":flamingo_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":flamingo_c4" to=":flamingo_w5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":flamingo_c5" to=":flamingo_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":flamingo_w0" to=":flamingo_c5" fromLane="0" toLane="0" tl="flamingo" linkIndex="23" dir="s" state="M"/>
    <connection from=":flamingo_w0" to="flamingo_west_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sb_flamingo_pocket" to=":flamingo_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":flamingo_w1" to=":flamingo_c1" fromLane="0" toLane="0" tl="flamingo" linkIndex="19" dir="s" state="M"/>
    <connection from=":flamingo_w1" to="nb_flamingo_sands" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="flamingo_east_in" to=":flamingo_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":flamingo_w2" to=":flamingo_c2" fromLane="0" toLane="0" tl="flamingo" linkIndex="20" dir="s" state="M"/>
    <connection from=":flamingo_w2" to="flamingo_east_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nb_flamingo_pocket" to=":flamingo_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":flamingo_w3" to=":flamingo_c4" fromLane="0" toLane="0" tl="flamingo" linkIndex="22" dir="s" state="M"/>
    <connection from=":flamingo_w3" to="sb_flamingo_hotelW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="flamingo_west_in" to=":flamingo_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":flamingo_w4" to=":flamingo_c0" fromLane="0" toLane="0" tl="flamingo" linkIndex="18" dir="s" state="M"/>
    <connection from=":flamingo_w5" to=":flamingo_c3" fromLane="0" toLane="0" tl="flamingo" linkIndex="21" dir="s" state="M"/>
    <connection from=":flamingo_east_w0" to="flamingo_east_in" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="flamingo_east_out" to=":flamingo_east_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":flamingo_nbp_w0" to="nb_flamingo_pocket" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nb_mid_flamingo" to=":flamingo_nbp_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":flamingo_sbp_w0" to="sb_flamingo_pocket" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sb_sands_flamingo" to=":flamingo_sbp_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":flamingo_west_w0" to="flamingo_west_in" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="flamingo_west_out" to=":flamingo_west_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":harmon_c0" to=":harmon_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":harmon_c1" to=":harmon_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":harmon_c2" to=":harmon_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":harmon_c3" to=":harmon_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":harmon_c4" to=":harmon_w5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":harmon_c5" to=":harmon_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":harmon_w0" to=":harmon_c5" fromLane="0" toLane="0" tl="harmon" linkIndex="23" dir="s" state="M"/>
    <connection from=":harmon_w0" to="harmon_west_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sb_harmon_pocket" to=":harmon_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":harmon_w1" to=":harmon_c1" fromLane="0" toLane="0" tl="harmon" linkIndex="19" dir="s" state="M"/>
    <connection from=":harmon_w1" to="nb_harmon_mid" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="harmon_east_in" to=":harmon_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":harmon_w2" to=":harmon_c2" fromLane="0" toLane="0" tl="harmon" linkIndex="20" dir="s" state="M"/>
    <connection from=":harmon_w2" to="harmon_east_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nb_harmon_pocket" to=":harmon_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":harmon_w3" to=":harmon_c4" fromLane="0" toLane="0" tl="harmon" linkIndex="22" dir="s" state="M"/>
    <connection from=":harmon_w3" to="sb_harmon_tropicana" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="harmon_west_in" to=":harmon_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":harmon_w4" to=":harmon_c0" fromLane="0" toLane="0" tl="harmon" linkIndex="18" dir="s" state="M"/>
    <connection from=":harmon_w5" to=":harmon_c3" fromLane="0" toLane="0" tl="harmon" linkIndex="21" dir="s" state="M"/>
    <connection from=":harmon_east_w0" to="harmon_east_in" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="harmon_east_out" to=":harmon_east_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":harmon_nbp_w0" to="nb_harmon_pocket" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nb_hotelE_harmon" to=":harmon_nbp_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":harmon_sbp_w0" to="sb_harmon_pocket" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sb_mid_harmon" to=":harmon_sbp_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":harmon_west_w0" to="harmon_west_in" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="harmon_west_out" to=":harmon_west_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hotelE_in_c0" to=":hotelE_in_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hotelE_in_w0" to="nb_hotelE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hotelE_in_w1" to=":hotelE_in_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="nb_tropicana_hotelE" to=":hotelE_in_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hotelE_out_c0" to=":hotelE_out_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hotelE_out_w0" to="nb_hotelE_harmon" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hotelE_out_w1" to=":hotelE_out_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="nb_hotelE" to=":hotelE_out_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hotelW_in_c0" to=":hotelW_in_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hotelW_in_w0" to=":hotelW_in_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="sb_flamingo_hotelW" to=":hotelW_in_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hotelW_in_w1" to="sb_hotelW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hotelW_out_c0" to=":hotelW_out_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hotelW_out_w0" to=":hotelW_out_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="sb_hotelW" to=":hotelW_out_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hotelW_out_w1" to="sb_hotelW_mid" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":midblock_c0" to=":midblock_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":midblock_c1" to=":midblock_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":midblock_w0" to=":midblock_c1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":midblock_w0" to="sb_mid_harmon" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sb_hotelW_mid" to=":midblock_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":midblock_w1" to="nb_mid_flamingo" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nb_harmon_mid" to=":midblock_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":midblock_w2" to=":midblock_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sands_c0" to=":sands_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sands_c1" to=":sands_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sands_c2" to=":sands_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sands_c3" to=":sands_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sands_c4" to=":sands_w5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sands_c5" to=":sands_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sands_w0" to=":sands_c5" fromLane="0" toLane="0" tl="sands" linkIndex="23" dir="s" state="M"/>
    <connection from=":sands_w0" to="sands_west_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sb_sands_pocket" to=":sands_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sands_w1" to=":sands_c1" fromLane="0" toLane="0" tl="sands" linkIndex="19" dir="s" state="M"/>
    <connection from=":sands_w1" to="nb_north" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sands_east_in" to=":sands_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sands_w2" to=":sands_c2" fromLane="0" toLane="0" tl="sands" linkIndex="20" dir="s" state="M"/>
    <connection from=":sands_w2" to="sands_east_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nb_sands_pocket" to=":sands_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sands_w3" to=":sands_c4" fromLane="0" toLane="0" tl="sands" linkIndex="22" dir="s" state="M"/>
    <connection from=":sands_w3" to="sb_sands_flamingo" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sands_west_in" to=":sands_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sands_w4" to=":sands_c0" fromLane="0" toLane="0" tl="sands" linkIndex="18" dir="s" state="M"/>
    <connection from=":sands_w5" to=":sands_c3" fromLane="0" toLane="0" tl="sands" linkIndex="21" dir="s" state="M"/>
    <connection from=":sands_east_w0" to="sands_east_in" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sands_east_out" to=":sands_east_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sands_nbp_w0" to="nb_sands_pocket" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nb_flamingo_sands" to=":sands_nbp_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sands_sbp_w0" to="sb_sands_pocket" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sb_north" to=":sands_sbp_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sands_west_w0" to="sands_west_in" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sands_west_out" to=":sands_west_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":tropicana_c0" to=":tropicana_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":tropicana_c1" to=":tropicana_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":tropicana_c2" to=":tropicana_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":tropicana_c3" to=":tropicana_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":tropicana_c4" to=":tropicana_w5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":tropicana_c5" to=":tropicana_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":tropicana_w0" to=":tropicana_c5" fromLane="0" toLane="0" tl="tropicana" linkIndex="23" dir="s" state="M"/>
    <connection from=":tropicana_w0" to="tropicana_west_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sb_tropicana_pocket" to=":tropicana_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":tropicana_w1" to=":tropicana_c1" fromLane="0" toLane="0" tl="tropicana" linkIndex="19" dir="s" state="M"/>
    <connection from=":tropicana_w1" to="nb_tropicana_hotelE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="tropicana_east_in" to=":tropicana_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":tropicana_w2" to=":tropicana_c2" fromLane="0" toLane="0" tl="tropicana" linkIndex="20" dir="s" state="M"/>
    <connection from=":tropicana_w2" to="tropicana_east_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nb_tropicana_pocket" to=":tropicana_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":tropicana_w3" to=":tropicana_c4" fromLane="0" toLane="0" tl="tropicana" linkIndex="22" dir="s" state="M"/>
    <connection from=":tropicana_w3" to="sb_south" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="tropicana_west_in" to=":tropicana_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":tropicana_w4" to=":tropicana_c0" fromLane="0" toLane="0" tl="tropicana" linkIndex="18" dir="s" state="M"/>
    <connection from=":tropicana_w5" to=":tropicana_c3" fromLane="0" toLane="0" tl="tropicana" linkIndex="21" dir="s" state="M"/>
    <connection from=":tropicana_east_w0" to="tropicana_east_in" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="tropicana_east_out" to=":tropicana_east_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":tropicana_nbp_w0" to="nb_tropicana_pocket" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nb_south" to=":tropicana_nbp_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":tropicana_sbp_w0" to="sb_tropicana_pocket" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sb_harmon_tropicana" to=":tropicana_sbp_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":tropicana_west_w0" to="tropicana_west_in" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="tropicana_west_out" to=":tropicana_west_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
