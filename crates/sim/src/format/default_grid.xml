<Grid>
	<Position X="5" Y="7" Dir="0"/>
	<Position X="9" Y="11" Dir="0"/>
	<Position X="7" Y="9" Dir="0"/>
	<Position X="7" Y="5" Dir="0"/>
	<Position X="9" Y="3" Dir="0"/>
</Grid>
