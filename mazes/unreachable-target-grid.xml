<Grid>
	<Position X="3" Y="3" Dir="0.0"/>
</Grid>
