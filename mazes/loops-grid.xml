<Grid>
	<Position X="3" Y="1" Dir="90.0"/>
</Grid>
