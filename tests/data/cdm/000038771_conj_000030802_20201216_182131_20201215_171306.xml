<?xml version="1.0" encoding="UTF-8"?>
<cdm xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sanaregistry.org/r/ndmxml/ndmxml-1.0-master.xsd" id="CCSDS_CDM_VERS" version="1.0">
  <header>
    <CREATION_DATE>2020-12-15T17:13:06.000</CREATION_DATE>
    <ORIGINATOR>CARA</ORIGINATOR>
    <MESSAGE_FOR>METOP-B</MESSAGE_FOR>
    <MESSAGE_ID>000038771_conj_000030802_20201216_182131_20201215_171306</MESSAGE_ID>
  </header>
  <body>
    <relativeMetadataData>
      <COMMENT>SCREENING_OPTION = Covariance</COMMENT>
      <TCA>2020-12-16T18:21:31.413</TCA>
      <MISS_DISTANCE units="m">148</MISS_DISTANCE>
      <RELATIVE_SPEED units="m/s">1390</RELATIVE_SPEED>
      <relativeStateVector>
        <RELATIVE_POSITION_R units="m">36.3</RELATIVE_POSITION_R>
        <RELATIVE_POSITION_T units="m">-142.7</RELATIVE_POSITION_T>
        <RELATIVE_POSITION_N units="m">-12.7</RELATIVE_POSITION_N>
        <RELATIVE_VELOCITY_R units="m/s">9.6</RELATIVE_VELOCITY_R>
        <RELATIVE_VELOCITY_T units="m/s">-122.4</RELATIVE_VELOCITY_T>
        <RELATIVE_VELOCITY_N units="m/s">1384.8</RELATIVE_VELOCITY_N>
      </relativeStateVector>
      <COLLISION_PROBABILITY>1.559e-03</COLLISION_PROBABILITY>
      <COLLISION_PROBABILITY_METHOD>FOSTER-1992</COLLISION_PROBABILITY_METHOD>
    </relativeMetadataData>
    <segment>
      <metadata>
        <COMMENT>HBR = 10 [m]</COMMENT>
        <OBJECT>OBJECT1</OBJECT>
        <OBJECT_DESIGNATOR>000038771</OBJECT_DESIGNATOR>
        <CATALOG_NAME>SATCAT</CATALOG_NAME>
        <OBJECT_NAME>METOP-B</OBJECT_NAME>
        <INTERNATIONAL_DESIGNATOR>2012-049A</INTERNATIONAL_DESIGNATOR>
        <EPHEMERIS_NAME>NONE</EPHEMERIS_NAME>
        <COVARIANCE_METHOD>CALCULATED</COVARIANCE_METHOD>
        <MANEUVERABLE>N/A</MANEUVERABLE>
        <REF_FRAME>EME2000</REF_FRAME>
        <GRAVITY_MODEL>EGM-96: 36D 36O</GRAVITY_MODEL>
        <ATMOSPHERIC_MODEL>JBH09</ATMOSPHERIC_MODEL>
        <N_BODY_PERTURBATIONS>MOON,SUN</N_BODY_PERTURBATIONS>
        <SOLAR_RAD_PRESSURE>YES</SOLAR_RAD_PRESSURE>
        <EARTH_TIDES>YES</EARTH_TIDES>
        <INTRACK_THRUST>NO</INTRACK_THRUST>
      </metadata>
      <data>
        <odParameters>
          <COMMENT>COVARIANCE_SCALE_FACTOR = 1.000</COMMENT>
          <COMMENT>EXCLUSION_VOLUME_RADIUS = 19 [m]</COMMENT>
          <COMMENT>OD_DATA_SOURCE = ASW</COMMENT>
          <RECOMMENDED_OD_SPAN units="d">3.47</RECOMMENDED_OD_SPAN>
          <ACTUAL_OD_SPAN units="d">3.47</ACTUAL_OD_SPAN>
          <OBS_AVAILABLE>1537</OBS_AVAILABLE>
          <OBS_USED>1535</OBS_USED>
          <TRACKS_AVAILABLE>192</TRACKS_AVAILABLE>
          <TRACKS_USED>192</TRACKS_USED>
          <RESIDUALS_ACCEPTED units="%">98.8</RESIDUALS_ACCEPTED>
          <WEIGHTED_RMS>0.981</WEIGHTED_RMS>
        </odParameters>
        <additionalParameters>
          <COMMENT>Apogee Altitude = 849 [km]</COMMENT>
          <COMMENT>Perigee Altitude = 810 [km]</COMMENT>
          <COMMENT>Inclination = 98.7 [deg]</COMMENT>
          <CD_AREA_OVER_MASS units="m**2/kg">0.025436</CD_AREA_OVER_MASS>
          <CR_AREA_OVER_MASS units="m**2/kg">0.013967</CR_AREA_OVER_MASS>
          <SEDR units="W/kg">0.000017</SEDR>
        </additionalParameters>
        <stateVector>
          <COMMENT>DCP Density Forecast Uncertainty = 1.647667120000000096e-01</COMMENT>
          <COMMENT>DCP Sensitivity Vector RTN Pos = -3.873094881112000287e-01 2.871703888183526132e+01 6.994560120099999750e-03 [m]</COMMENT>
          <COMMENT>DCP Sensitivity Vector RTN Vel = -2.963155115590000027e-02 1.982430713999999998e-04 -1.824772800000000142e-05 [m/sec]</COMMENT>
          <X units="km">-6.481656828009565743e+02</X>
          <Y units="km">9.269890664998840748e+02</Y>
          <Z units="km">-7.116987455120400227e+03</Z>
          <X_DOT units="km/s">4.982512113448007263e+00</X_DOT>
          <Y_DOT units="km/s">5.501624750768661087e+00</Y_DOT>
          <Z_DOT units="km/s">2.616853020494044890e-01</Z_DOT>
        </stateVector>
        <covarianceMatrix>
          <CR_R units="m**2">7.683243528714081449e+00</CR_R>
          <CT_R units="m**2">1.476660904279487063e+01</CT_R>
          <CT_T units="m**2">2.362840899799470833e+02</CT_T>
          <CN_R units="m**2">1.214809655122385035e+00</CN_R>
          <CN_T units="m**2">2.785435123363704246e+00</CN_T>
          <CN_N units="m**2">1.369452213014465958e+00</CN_N>
          <CRDOT_R units="m**2/s">-1.270450664972271049e-02</CRDOT_R>
          <CRDOT_T units="m**2/s">-2.282953019325794919e-01</CRDOT_T>
          <CRDOT_N units="m**2/s">-2.385532871291790123e-03</CRDOT_N>
          <CRDOT_RDOT units="m**2/s**2">2.239743324247000112e-04</CRDOT_RDOT>
          <CTDOT_R units="m**2/s">-7.927487828546563378e-03</CTDOT_R>
          <CTDOT_T units="m**2/s">-1.577931809604814911e-02</CTDOT_T>
          <CTDOT_N units="m**2/s">-1.254694694432385935e-03</CTDOT_N>
          <CTDOT_RDOT units="m**2/s**2">1.367724190259999987e-05</CTDOT_RDOT>
          <CTDOT_TDOT units="m**2/s**2">8.181835755499999692e-06</CTDOT_TDOT>
          <CNDOT_R units="m**2/s">1.272541785341680005e-03</CNDOT_R>
          <CNDOT_T units="m**2/s">1.960751335150146945e-03</CNDOT_T>
          <CNDOT_N units="m**2/s">8.383148400644000386e-04</CNDOT_N>
          <CNDOT_RDOT units="m**2/s**2">-1.912158907299999797e-06</CNDOT_RDOT>
          <CNDOT_TDOT units="m**2/s**2">-1.314824857899999989e-06</CNDOT_TDOT>
          <CNDOT_NDOT units="m**2/s**2">5.451033902700000245e-06</CNDOT_NDOT>
        </covarianceMatrix>
      </data>
    </segment>
    <segment>
      <metadata>
        <OBJECT>OBJECT2</OBJECT>
        <OBJECT_DESIGNATOR>000030802</OBJECT_DESIGNATOR>
        <CATALOG_NAME>SATCAT</CATALOG_NAME>
        <OBJECT_NAME>FENGYUN 1C DEB</OBJECT_NAME>
        <INTERNATIONAL_DESIGNATOR>1999-025AUL</INTERNATIONAL_DESIGNATOR>
        <EPHEMERIS_NAME>NONE</EPHEMERIS_NAME>
        <COVARIANCE_METHOD>CALCULATED</COVARIANCE_METHOD>
        <MANEUVERABLE>N/A</MANEUVERABLE>
        <REF_FRAME>EME2000</REF_FRAME>
        <GRAVITY_MODEL>EGM-96: 36D 36O</GRAVITY_MODEL>
        <ATMOSPHERIC_MODEL>JBH09</ATMOSPHERIC_MODEL>
        <N_BODY_PERTURBATIONS>MOON,SUN</N_BODY_PERTURBATIONS>
        <SOLAR_RAD_PRESSURE>YES</SOLAR_RAD_PRESSURE>
        <EARTH_TIDES>YES</EARTH_TIDES>
        <INTRACK_THRUST>NO</INTRACK_THRUST>
      </metadata>
      <data>
        <odParameters>
          <COMMENT>COVARIANCE_SCALE_FACTOR = 1.000</COMMENT>
          <COMMENT>EXCLUSION_VOLUME_RADIUS = 1 [m]</COMMENT>
          <COMMENT>OD_DATA_SOURCE = ASW</COMMENT>
          <RECOMMENDED_OD_SPAN units="d">10.46</RECOMMENDED_OD_SPAN>
          <ACTUAL_OD_SPAN units="d">10.46</ACTUAL_OD_SPAN>
          <OBS_AVAILABLE>117</OBS_AVAILABLE>
          <OBS_USED>117</OBS_USED>
          <TRACKS_AVAILABLE>37</TRACKS_AVAILABLE>
          <TRACKS_USED>37</TRACKS_USED>
          <RESIDUALS_ACCEPTED units="%">99.3</RESIDUALS_ACCEPTED>
          <WEIGHTED_RMS>1.999</WEIGHTED_RMS>
        </odParameters>
        <additionalParameters>
          <COMMENT>Apogee Altitude = 838 [km]</COMMENT>
          <COMMENT>Perigee Altitude = 816 [km]</COMMENT>
          <COMMENT>Inclination = 99.0 [deg]</COMMENT>
          <CD_AREA_OVER_MASS units="m**2/kg">0.368202</CD_AREA_OVER_MASS>
          <CR_AREA_OVER_MASS units="m**2/kg">0.163365</CR_AREA_OVER_MASS>
          <SEDR units="W/kg">0.000252</SEDR>
        </additionalParameters>
        <stateVector>
          <COMMENT>DCP Density Forecast Uncertainty = 1.623678020000000055e-01</COMMENT>
          <COMMENT>DCP Sensitivity Vector RTN Pos = -4.801379245635230220e+00 4.427275242382224292e+02 1.022136498463000059e-01 [m]</COMMENT>
          <COMMENT>DCP Sensitivity Vector RTN Vel = -4.562554467571000028e-01 2.614575239699999925e-03 -2.863352659999999963e-04 [m/sec]</COMMENT>
          <X units="km">-6.482740520776345647e+02</X>
          <Y units="km">9.268963767217434224e+02</Y>
          <Z units="km">-7.117026364640449174e+03</Z>
          <X_DOT units="km/s">5.918926309117458651e+00</X_DOT>
          <Y_DOT units="km/s">4.499120561210834701e+00</Y_DOT>
          <Z_DOT units="km/s">3.609891954119575502e-02</Z_DOT>
        </stateVector>
        <covarianceMatrix>
          <CR_R units="m**2">3.688812315520926859e+02</CR_R>
          <CT_R units="m**2">4.856197018207647034e+02</CT_R>
          <CT_T units="m**2">4.570432726780077792e+04</CT_T>
          <CN_R units="m**2">3.686058522872274779e+01</CN_R>
          <CN_T units="m**2">-1.816618949014803945e+02</CN_T>
          <CN_N units="m**2">1.954636965227513201e+02</CN_N>
          <CRDOT_R units="m**2/s">-3.967292174648184844e-01</CRDOT_R>
          <CRDOT_T units="m**2/s">-4.634520130623936041e+01</CRDOT_T>
          <CRDOT_N units="m**2/s">1.896790123929004979e-01</CRDOT_N>
          <CRDOT_RDOT units="m**2/s**2">4.715616123187629793e-02</CRDOT_RDOT>
          <CTDOT_R units="m**2/s">-3.788946298007134228e-01</CTDOT_R>
          <CTDOT_T units="m**2/s">-5.556539114581278138e-01</CTDOT_T>
          <CTDOT_N units="m**2/s">-3.808211760008518160e-02</CTDOT_N>
          <CTDOT_RDOT units="m**2/s**2">4.664407248818999881e-04</CTDOT_RDOT>
          <CTDOT_TDOT units="m**2/s**2">3.893708483682000116e-04</CTDOT_TDOT>
          <CNDOT_R units="m**2/s">-5.158331160480511546e-02</CNDOT_R>
          <CNDOT_T units="m**2/s">1.576874622567932815e-01</CNDOT_T>
          <CNDOT_N units="m**2/s">1.396313381898562911e-01</CNDOT_N>
          <CNDOT_RDOT units="m**2/s**2">-9.145286951270000517e-05</CNDOT_RDOT>
          <CNDOT_TDOT units="m**2/s**2">5.324711693199999881e-05</CNDOT_TDOT>
          <CNDOT_NDOT units="m**2/s**2">5.069327252167000379e-04</CNDOT_NDOT>
        </covarianceMatrix>
      </data>
    </segment>
  </body>
</cdm>
