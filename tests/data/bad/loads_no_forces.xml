<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="30000">
	<ExternalLoads name="grf">
		<objects>
		</objects>
		<groups />
		<datafile>loads_data.mot</datafile>
	</ExternalLoads>
</OpenSimDocument>
