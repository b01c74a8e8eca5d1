<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="30000">
	<ExternalLoads name="WalkingGRF">
		<objects>
			<ExternalForce name="right">
				<!--Flag indicating whether the force is disabled or not. Disabled means that the force is not active in subsequent dynamics realizations.-->
				<isDisabled>false</isDisabled>
				<!--Name of the body the force is applied to.-->
				<applied_to_body>calcn_r</applied_to_body>
				<!--Name of the body the force is expressed in (default is ground).-->
				<force_expressed_in_body>ground</force_expressed_in_body>
				<!--Name of the body the point is expressed in (default is ground).-->
				<point_expressed_in_body>ground</point_expressed_in_body>
				<!--Identifier (string) to locate the force to be applied in the data source.-->
				<force_identifier>ground_force_v</force_identifier>
				<!--Identifier (string) to locate the point to be applied in the data source.-->
				<point_identifier>ground_force_p</point_identifier>
				<!--Identifier (string) to locate the torque to be applied in the data source.-->
				<torque_identifier>ground_torque_</torque_identifier>
				<!--Name of the data source (Storage) that will supply the force data.-->
				<data_source_name>Unassigned</data_source_name>
			</ExternalForce>
			<ExternalForce name="left">
				<!--Flag indicating whether the force is disabled or not. Disabled means that the force is not active in subsequent dynamics realizations.-->
				<isDisabled>false</isDisabled>
				<!--Name of the body the force is applied to.-->
				<applied_to_body>calcn_l</applied_to_body>
				<!--Name of the body the force is expressed in (default is ground).-->
				<force_expressed_in_body>ground</force_expressed_in_body>
				<!--Name of the body the point is expressed in (default is ground).-->
				<point_expressed_in_body>ground</point_expressed_in_body>
				<!--Identifier (string) to locate the force to be applied in the data source.-->
				<force_identifier>1_ground_force_v</force_identifier>
				<!--Identifier (string) to locate the point to be applied in the data source.-->
				<point_identifier>1_ground_force_p</point_identifier>
				<!--Identifier (string) to locate the torque to be applied in the data source.-->
				<torque_identifier>1_ground_torque_</torque_identifier>
				<!--Name of the data source (Storage) that will supply the force data.-->
				<data_source_name>Unassigned</data_source_name>
			</ExternalForce>
		</objects>
		<groups />
		<!--Storage file (.sto) containing (3) components of force and/or torque and point of application.Note: this file overrides the data source specified by the individual external forces if specified.-->
		<datafile>loads_data.mot</datafile>
	</ExternalLoads>
</OpenSimDocument>

<!--robowalk-fuzz-data-->
subject01_walk1_grf.mot																		
version=1																		
nRows=8																		
nColumns=19																		
inDegrees=yes																		
endheader																		
time	ground_force_vx	ground_force_vy	ground_force_vz	ground_force_px	ground_force_py	ground_force_pz	1_ground_force_vx	1_ground_force_vy	1_ground_force_vz	1_ground_force_px	1_ground_force_py	1_ground_force_pz	ground_torque_x	ground_torque_y	ground_torque_z	1_ground_torque_x	1_ground_torque_y	1_ground_torque_z
0	101.5119767	745.4661142	-47.44870554	0.37898285	-0.0075	0.12774652	17.26938127	20.49185173	-7.46930128	0.81009656	-0.0075	-0.05354309	0	13.53783445	0	1.5550397	-0.75741936	6.88030347
0.0017	103.2043876	743.0973413	-46.86966548	0.37809513	-0.0075	0.12810137	18.91380164	28.77852948	-7.85752687	0.80990349	-0.0075	-0.05269428	0	12.55074067	0	1.31259011	-0.63901732	6.11982231
0.0033	104.8844976	740.7135492	-46.28801443	0.37719739	-0.0075	0.12845514	20.50537239	37.07206456	-8.27207954	0.80968278	-0.0075	-0.05191409	0	11.57152058	0	1.08561207	-0.52055993	5.37458208
0.005	106.5399203	738.2996154	-45.70129774	0.37628513	-0.0075	0.1288046	21.99210933	45.37815047	-8.73769237	0.80943495	-0.0075	-0.05120007	0	10.60988307	0	0.87630199	-0.40049053	4.6557842
0.0067	108.1584244	735.8401938	-45.10743176	0.37535383	-0.0075	0.12914662	23.32367317	53.70013711	-9.27610776	0.80916055	-0.0075	-0.05054975	0	9.67494474	0	0.68661917	-0.2770961	3.97370615
0.0083	109.7278112	733.3196148	-44.50479585	0.37439896	-0.0075	0.12947833	24.45219084	62.03819738	-9.90472197	0.8088601	-0.0075	-0.04996068	0	8.77488102	0	0.51813671	-0.14856526	3.33725661
0.01	111.2361372	730.7218514	-43.8924258	0.37341601	-0.0075	0.12979706	25.33324305	70.38865867	-10.63559089	0.80853414	-0.0075	-0.04943038	0	7.91679523	0	0.37190981	-0.01302259	2.75372328
0.0117	112.6717298	728.0304566	-43.27004355	0.37240058	-0.0075	0.1301005	25.92666846	78.74372232	-11.47467876	0.80818319	-0.0075	-0.04895641	0	7.10650506	0	0.2483853	0.13135323	2.22847799
