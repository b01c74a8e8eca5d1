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
