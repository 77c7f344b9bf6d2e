<Lab Name="Dead ends" Height="14" Width="28">
	<Beacon X="27" Y="13" Height="4.0"/>
	<Target X="27" Y="13" Radius="1.0"/>
	<Row Pos="12" Pattern="  |  |  |  |  |  |  |  |  |  |  |  |     "/>
	<Row Pos="11" Pattern="  +  +  +  +  +  +  +  +  +  +  +  +  +  "/>
	<Row Pos="10" Pattern="  |  |  |  |  |  |  |  |  |  |  |  |  |  "/>
	<Row Pos="9" Pattern="  +  +  +  +  +  +  +  +  +  +  +  +  +  "/>
	<Row Pos="8" Pattern="                                      |  "/>
	<Row Pos="7" Pattern="  +--+--+--+--+--+--+--+--+--+--+--+  +  "/>
	<Row Pos="6" Pattern="  |  |     |     |     |     |     |  |  "/>
	<Row Pos="5" Pattern="  +  +  +--+  +--+  +--+  +--+  +--+  +  "/>
	<Row Pos="4" Pattern="  |                                      "/>
	<Row Pos="3" Pattern="  +--+  +--+--+--+--+--+--+--+--+--+--+--"/>
	<Row Pos="2" Pattern="     |                                   "/>
	<Row Pos="1" Pattern="--+  +--+--+--+--+--+--+--+--+--+--+--+  "/>
	<Row Pos="0" Pattern="                                         "/>
</Lab>
