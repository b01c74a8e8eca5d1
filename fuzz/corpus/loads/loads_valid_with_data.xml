<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="30000">
	<ExternalLoads name="grf">
		<objects>
			<ExternalForce name="right">
				<isDisabled>false</isDisabled>
				<applied_to_body>calcn_r</applied_to_body>
				<force_expressed_in_body>ground</force_expressed_in_body>
				<point_expressed_in_body>ground</point_expressed_in_body>
				<force_identifier>r_v</force_identifier>
				<point_identifier>r_p</point_identifier>
				<torque_identifier>r_t</torque_identifier>
				<data_source_name>Unassigned</data_source_name>
			</ExternalForce>
			<ExternalForce name="left">
				<isDisabled>false</isDisabled>
				<applied_to_body>calcn_l</applied_to_body>
				<force_expressed_in_body>ground</force_expressed_in_body>
				<point_expressed_in_body>ground</point_expressed_in_body>
				<force_identifier>l_v</force_identifier>
				<point_identifier>l_p</point_identifier>
				<torque_identifier></torque_identifier>
				<data_source_name>Unassigned</data_source_name>
			</ExternalForce>
		</objects>
		<groups />
		<datafile>loads_data.mot</datafile>
	</ExternalLoads>
</OpenSimDocument>

<!--robowalk-fuzz-data-->
grf
version=1
nRows=5
nColumns=16
inDegrees=yes
endheader
time	r_vx	r_vy	r_vz	r_px	r_py	r_pz	r_tx	r_ty	r_tz	l_vx	l_vy	l_vz	l_px	l_py	l_pz
0.00	10.5	20.5	30.5	40.5	50.5	60.5	70.5	80.5	90.5	100.5	110.5	120.5	130.5	140.5	150.5
0.01	11.5	21.5	31.5	41.5	51.5	61.5	71.5	81.5	91.5	101.5	111.5	121.5	131.5	141.5	151.5
0.02	12.5	22.5	32.5	42.5	52.5	62.5	72.5	82.5	92.5	102.5	112.5	122.5	132.5	142.5	152.5
0.03	13.5	23.5	33.5	43.5	53.5	63.5	73.5	83.5	93.5	103.5	113.5	123.5	133.5	143.5	153.5
0.04	14.5	24.5	34.5	44.5	54.5	64.5	74.5	84.5	94.5	104.5	114.5	124.5	134.5	144.5	154.5
