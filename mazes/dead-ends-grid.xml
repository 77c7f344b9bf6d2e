<Grid>
	<Position X="1" Y="1" Dir="0.0"/>
</Grid>
