<Grid>
	<Position X="3" Y="3" Dir="45.0"/>
</Grid>
