<Grid>
	<Position X="1" Y="9" Dir="0.0"/>
</Grid>
