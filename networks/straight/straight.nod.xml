<?xml version="1.0" encoding="UTF-8"?>
<!-- A plain 1 km straight road along +x from (0, 0), split in the middle by a priority node. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="start" x="0.00" y="0.00" type="priority"/>
    <node id="mid" x="500.00" y="0.00" type="priority"/>
    <node id="end" x="1000.00" y="0.00" type="priority"/>
</nodes>
