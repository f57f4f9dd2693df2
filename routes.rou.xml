<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 06:27:18.215775 by Eclipse SUMO randomTrips.py v1.28.0
<configuration>
    <net-file value="/work/corpus/train/.sumo-cache/e18-motorway-43948036f6a6.net.xml"/>
    <output-trip-file value="/work/corpus/train/.sumo-cache/sumo-aoqouhsx/background.rou.trips.xml"/>
    <prefix value="bg"/>
    <trip-attributes value="type=&quot;bgmix&quot;"/>
    <speed-exponent value="2.0"/>
    <fringe-factor value="5"/>
    <edge-permission value="passenger"/>
    <seed value="303"/>
    <min-distance value="300.0"/>
    <end value="1200.0"/>
    <period value="1.5"/>
</configuration>
-->

<!-- generated on 2026-12-12T06:27:18.197492+00:00 by Eclipse SUMO duarouter 1.28.0
<duarouterConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/duarouterConfiguration.xsd">

    <input>
        <net-file value="/work/corpus/train/.sumo-cache/e18-motorway-43948036f6a6.net.xml"/>
        <route-files value="/work/corpus/train/.sumo-cache/sumo-aoqouhsx/background.rou.trips.xml"/>
    </input>

    <output>
        <output-file value="routes.rou.xml"/>
        <alternatives-output value="NUL"/>
    </output>

    <report>
        <no-warnings value="true"/>
        <ignore-errors value="true"/>
        <no-step-log value="true"/>
    </report>

</duarouterConfiguration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vehicle id="bg0" type="bgmix" depart="0.00">
        <route edges="SS_e_SS3 SS3_S3 S3_N3 ramp_W_on3"/>
    </vehicle>
    <vehicle id="bg1" type="bgmix" depart="1.50">
        <route edges="ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1"/>
    </vehicle>
    <vehicle id="bg2" type="bgmix" depart="3.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3"/>
    </vehicle>
    <vehicle id="bg3" type="bgmix" depart="4.50">
        <route edges="mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg4" type="bgmix" depart="6.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1"/>
    </vehicle>
    <vehicle id="bg5" type="bgmix" depart="7.50">
        <route edges="mw_E_start_E_off0-AddedOffRampEdge ramp_E_off0 S0_N0 ramp_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg6" type="bgmix" depart="9.00">
        <route edges="mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 S0_SS0"/>
    </vehicle>
    <vehicle id="bg7" type="bgmix" depart="10.50">
        <route edges="mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg8" type="bgmix" depart="12.00">
        <route edges="ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2"/>
    </vehicle>
    <vehicle id="bg9" type="bgmix" depart="13.50">
        <route edges="mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3"/>
    </vehicle>
    <vehicle id="bg10" type="bgmix" depart="15.00">
        <route edges="mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 S0_SS0 SS0_SS_w"/>
    </vehicle>
    <vehicle id="bg11" type="bgmix" depart="16.50">
        <route edges="mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2"/>
    </vehicle>
    <vehicle id="bg12" type="bgmix" depart="18.00">
        <route edges="mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg13" type="bgmix" depart="19.50">
        <route edges="mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2"/>
    </vehicle>
    <vehicle id="bg14" type="bgmix" depart="21.00">
        <route edges="ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0"/>
    </vehicle>
    <vehicle id="bg15" type="bgmix" depart="22.50">
        <route edges="mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg16" type="bgmix" depart="24.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg17" type="bgmix" depart="25.50">
        <route edges="S1_SS1 SS1_SS2 SS2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg18" type="bgmix" depart="27.00">
        <route edges="mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg19" type="bgmix" depart="28.50">
        <route edges="ramp_E_off2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg20" type="bgmix" depart="30.00">
        <route edges="mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg21" type="bgmix" depart="31.50">
        <route edges="SS3_S3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2"/>
    </vehicle>
    <vehicle id="bg22" type="bgmix" depart="33.00">
        <route edges="NN0_NN1 NN1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0"/>
    </vehicle>
    <vehicle id="bg23" type="bgmix" depart="34.50">
        <route edges="SS1_SS2 SS2_S2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg24" type="bgmix" depart="36.00">
        <route edges="NN3_NN2 NN2_N2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg25" type="bgmix" depart="37.50">
        <route edges="NN_w_NN0 NN0_N0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2"/>
    </vehicle>
    <vehicle id="bg26" type="bgmix" depart="39.00">
        <route edges="mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg27" type="bgmix" depart="40.50">
        <route edges="N3_NN3 NN3_NN_e NN_e_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg28" type="bgmix" depart="42.00">
        <route edges="mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN1 NN1_N1"/>
    </vehicle>
    <vehicle id="bg29" type="bgmix" depart="43.50">
        <route edges="mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg30" type="bgmix" depart="45.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg31" type="bgmix" depart="46.50">
        <route edges="NN0_NN1 NN1_N1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2"/>
    </vehicle>
    <vehicle id="bg32" type="bgmix" depart="48.00">
        <route edges="SS0_SS1 SS1_SS2"/>
    </vehicle>
    <vehicle id="bg33" type="bgmix" depart="49.50">
        <route edges="mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 N1_NN1 NN1_NN2"/>
    </vehicle>
    <vehicle id="bg34" type="bgmix" depart="51.00">
        <route edges="mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_SS3 SS3_SS_e"/>
    </vehicle>
    <vehicle id="bg35" type="bgmix" depart="52.50">
        <route edges="mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg36" type="bgmix" depart="54.00">
        <route edges="mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg37" type="bgmix" depart="55.50">
        <route edges="mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3"/>
    </vehicle>
    <vehicle id="bg38" type="bgmix" depart="57.00">
        <route edges="NN_e_NN3 NN3_N3 N3_S3 ramp_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg39" type="bgmix" depart="58.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge ramp_E_off0 S0_SS0 SS0_SS_w"/>
    </vehicle>
    <vehicle id="bg40" type="bgmix" depart="60.00">
        <route edges="mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2"/>
    </vehicle>
    <vehicle id="bg41" type="bgmix" depart="61.50">
        <route edges="SS0_S0 ramp_E_on0"/>
    </vehicle>
    <vehicle id="bg42" type="bgmix" depart="63.00">
        <route edges="mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2"/>
    </vehicle>
    <vehicle id="bg43" type="bgmix" depart="64.50">
        <route edges="mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0"/>
    </vehicle>
    <vehicle id="bg44" type="bgmix" depart="66.00">
        <route edges="mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0"/>
    </vehicle>
    <vehicle id="bg45" type="bgmix" depart="67.50">
        <route edges="ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg46" type="bgmix" depart="69.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN_w"/>
    </vehicle>
    <vehicle id="bg47" type="bgmix" depart="70.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1"/>
    </vehicle>
    <vehicle id="bg48" type="bgmix" depart="72.00">
        <route edges="mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg49" type="bgmix" depart="73.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg50" type="bgmix" depart="75.00">
        <route edges="mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3"/>
    </vehicle>
    <vehicle id="bg51" type="bgmix" depart="76.50">
        <route edges="ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 N3_NN3"/>
    </vehicle>
    <vehicle id="bg52" type="bgmix" depart="78.00">
        <route edges="N2_S2 S2_SS2 SS2_SS1 SS1_S1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg53" type="bgmix" depart="79.50">
        <route edges="NN_e_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1"/>
    </vehicle>
    <vehicle id="bg54" type="bgmix" depart="81.00">
        <route edges="mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 N3_NN3"/>
    </vehicle>
    <vehicle id="bg55" type="bgmix" depart="82.50">
        <route edges="mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 ramp_W_on0"/>
    </vehicle>
    <vehicle id="bg56" type="bgmix" depart="84.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN_w"/>
    </vehicle>
    <vehicle id="bg57" type="bgmix" depart="85.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 S2_SS2 SS2_SS1 SS1_S1"/>
    </vehicle>
    <vehicle id="bg58" type="bgmix" depart="87.00">
        <route edges="mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 S0_SS0 SS0_SS_w"/>
    </vehicle>
    <vehicle id="bg59" type="bgmix" depart="88.50">
        <route edges="mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg60" type="bgmix" depart="90.00">
        <route edges="mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2"/>
    </vehicle>
    <vehicle id="bg61" type="bgmix" depart="91.50">
        <route edges="mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg62" type="bgmix" depart="93.00">
        <route edges="mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1"/>
    </vehicle>
    <vehicle id="bg63" type="bgmix" depart="94.50">
        <route edges="ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 N1_NN1 NN1_NN2"/>
    </vehicle>
    <vehicle id="bg64" type="bgmix" depart="96.00">
        <route edges="ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg65" type="bgmix" depart="97.50">
        <route edges="mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg66" type="bgmix" depart="99.00">
        <route edges="mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 S2_SS2"/>
    </vehicle>
    <vehicle id="bg67" type="bgmix" depart="100.50">
        <route edges="mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg68" type="bgmix" depart="102.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2"/>
    </vehicle>
    <vehicle id="bg69" type="bgmix" depart="103.50">
        <route edges="mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3"/>
    </vehicle>
    <vehicle id="bg70" type="bgmix" depart="105.00">
        <route edges="mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg71" type="bgmix" depart="106.50">
        <route edges="N1_NN1 NN1_NN2 NN2_N2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2"/>
    </vehicle>
    <vehicle id="bg72" type="bgmix" depart="108.00">
        <route edges="mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 N3_NN3 NN3_NN_e"/>
    </vehicle>
    <vehicle id="bg73" type="bgmix" depart="109.50">
        <route edges="SS2_SS3 SS3_S3 ramp_E_on3"/>
    </vehicle>
    <vehicle id="bg74" type="bgmix" depart="111.00">
        <route edges="mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0"/>
    </vehicle>
    <vehicle id="bg75" type="bgmix" depart="112.50">
        <route edges="NN_e_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2"/>
    </vehicle>
    <vehicle id="bg76" type="bgmix" depart="114.00">
        <route edges="S1_N1 N1_NN1 NN1_NN2 NN2_N2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3"/>
    </vehicle>
    <vehicle id="bg77" type="bgmix" depart="115.50">
        <route edges="mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg78" type="bgmix" depart="117.00">
        <route edges="N3_S3 S3_SS3 SS3_SS2 SS2_S2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg79" type="bgmix" depart="118.50">
        <route edges="mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg80" type="bgmix" depart="120.00">
        <route edges="mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 N1_NN1 NN1_NN2 NN2_N2"/>
    </vehicle>
    <vehicle id="bg81" type="bgmix" depart="121.50">
        <route edges="mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_NN1 NN1_NN0"/>
    </vehicle>
    <vehicle id="bg82" type="bgmix" depart="123.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg83" type="bgmix" depart="124.50">
        <route edges="NN_w_NN0 NN0_N0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2"/>
    </vehicle>
    <vehicle id="bg84" type="bgmix" depart="126.00">
        <route edges="mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2"/>
    </vehicle>
    <vehicle id="bg85" type="bgmix" depart="127.50">
        <route edges="SS_w_SS0 SS0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 N3_NN3 NN3_NN_e"/>
    </vehicle>
    <vehicle id="bg86" type="bgmix" depart="129.00">
        <route edges="ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2"/>
    </vehicle>
    <vehicle id="bg87" type="bgmix" depart="130.50">
        <route edges="ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2"/>
    </vehicle>
    <vehicle id="bg88" type="bgmix" depart="132.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 S1_SS1 SS1_SS2"/>
    </vehicle>
    <vehicle id="bg89" type="bgmix" depart="133.50">
        <route edges="mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg90" type="bgmix" depart="135.00">
        <route edges="S2_SS2 SS2_SS1 SS1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3"/>
    </vehicle>
    <vehicle id="bg91" type="bgmix" depart="136.50">
        <route edges="mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 S1_SS1 SS1_SS2 SS2_S2"/>
    </vehicle>
    <vehicle id="bg92" type="bgmix" depart="138.00">
        <route edges="mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3"/>
    </vehicle>
    <vehicle id="bg93" type="bgmix" depart="139.50">
        <route edges="mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 ramp_E_on3"/>
    </vehicle>
    <vehicle id="bg94" type="bgmix" depart="141.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1"/>
    </vehicle>
    <vehicle id="bg95" type="bgmix" depart="142.50">
        <route edges="NN0_N0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2"/>
    </vehicle>
    <vehicle id="bg96" type="bgmix" depart="144.00">
        <route edges="mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 S1_SS1"/>
    </vehicle>
    <vehicle id="bg97" type="bgmix" depart="145.50">
        <route edges="mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg98" type="bgmix" depart="147.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge ramp_W_off3 N3_S3 S3_SS3 SS3_SS2 SS2_S2 S2_N2"/>
    </vehicle>
    <vehicle id="bg99" type="bgmix" depart="148.50">
        <route edges="SS_e_SS3 SS3_S3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg100" type="bgmix" depart="150.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1"/>
    </vehicle>
    <vehicle id="bg101" type="bgmix" depart="151.50">
        <route edges="mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg102" type="bgmix" depart="153.00">
        <route edges="mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1"/>
    </vehicle>
    <vehicle id="bg103" type="bgmix" depart="154.50">
        <route edges="NN_e_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_NN1 NN1_NN0"/>
    </vehicle>
    <vehicle id="bg104" type="bgmix" depart="156.00">
        <route edges="ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_SS3 SS3_SS_e"/>
    </vehicle>
    <vehicle id="bg105" type="bgmix" depart="157.50">
        <route edges="mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg106" type="bgmix" depart="159.00">
        <route edges="mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 S0_SS0 SS0_SS_w"/>
    </vehicle>
    <vehicle id="bg107" type="bgmix" depart="160.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2"/>
    </vehicle>
    <vehicle id="bg108" type="bgmix" depart="162.00">
        <route edges="mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg109" type="bgmix" depart="163.50">
        <route edges="NN2_NN1 NN1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg110" type="bgmix" depart="165.00">
        <route edges="mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg111" type="bgmix" depart="166.50">
        <route edges="mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2"/>
    </vehicle>
    <vehicle id="bg112" type="bgmix" depart="168.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg113" type="bgmix" depart="169.50">
        <route edges="NN0_NN1 NN1_N1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg114" type="bgmix" depart="171.00">
        <route edges="N2_NN2 NN2_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_NN1"/>
    </vehicle>
    <vehicle id="bg115" type="bgmix" depart="172.50">
        <route edges="NN_e_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 S0_SS0"/>
    </vehicle>
    <vehicle id="bg116" type="bgmix" depart="174.00">
        <route edges="mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg117" type="bgmix" depart="175.50">
        <route edges="mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 N2_NN2 NN2_NN1"/>
    </vehicle>
    <vehicle id="bg118" type="bgmix" depart="177.00">
        <route edges="N3_S3 S3_SS3 SS3_SS2 SS2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg119" type="bgmix" depart="178.50">
        <route edges="mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0"/>
    </vehicle>
    <vehicle id="bg120" type="bgmix" depart="180.00">
        <route edges="mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_SS3 SS3_SS_e"/>
    </vehicle>
    <vehicle id="bg121" type="bgmix" depart="181.50">
        <route edges="mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_SS3 SS3_SS_e"/>
    </vehicle>
    <vehicle id="bg122" type="bgmix" depart="183.00">
        <route edges="mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_SS3 SS3_SS_e"/>
    </vehicle>
    <vehicle id="bg123" type="bgmix" depart="184.50">
        <route edges="mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1"/>
    </vehicle>
    <vehicle id="bg124" type="bgmix" depart="186.00">
        <route edges="N2_NN2 NN2_NN1 NN1_N1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3"/>
    </vehicle>
    <vehicle id="bg125" type="bgmix" depart="187.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge ramp_E_off0 S0_SS0 SS0_SS_w"/>
    </vehicle>
    <vehicle id="bg126" type="bgmix" depart="189.00">
        <route edges="mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0"/>
    </vehicle>
    <vehicle id="bg127" type="bgmix" depart="190.50">
        <route edges="mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg128" type="bgmix" depart="192.00">
        <route edges="mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg129" type="bgmix" depart="193.50">
        <route edges="N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg130" type="bgmix" depart="195.00">
        <route edges="NN_e_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg131" type="bgmix" depart="196.50">
        <route edges="mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 S1_SS1 SS1_SS0 SS0_S0"/>
    </vehicle>
    <vehicle id="bg132" type="bgmix" depart="198.00">
        <route edges="mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0"/>
    </vehicle>
    <vehicle id="bg133" type="bgmix" depart="199.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3"/>
    </vehicle>
    <vehicle id="bg134" type="bgmix" depart="201.00">
        <route edges="SS_e_SS3 SS3_S3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1"/>
    </vehicle>
    <vehicle id="bg135" type="bgmix" depart="202.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge ramp_E_off0 S0_N0 N0_NN0"/>
    </vehicle>
    <vehicle id="bg136" type="bgmix" depart="204.00">
        <route edges="mw_E_on1_E_off2"/>
    </vehicle>
    <vehicle id="bg137" type="bgmix" depart="205.50">
        <route edges="mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg138" type="bgmix" depart="207.00">
        <route edges="NN_e_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3"/>
    </vehicle>
    <vehicle id="bg139" type="bgmix" depart="208.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN_w"/>
    </vehicle>
    <vehicle id="bg140" type="bgmix" depart="210.00">
        <route edges="mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 N3_NN3 NN3_NN_e"/>
    </vehicle>
    <vehicle id="bg141" type="bgmix" depart="211.50">
        <route edges="mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 ramp_W_on0"/>
    </vehicle>
    <vehicle id="bg142" type="bgmix" depart="213.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1"/>
    </vehicle>
    <vehicle id="bg143" type="bgmix" depart="214.50">
        <route edges="mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 S1_SS1 SS1_SS0 SS0_S0"/>
    </vehicle>
    <vehicle id="bg144" type="bgmix" depart="216.00">
        <route edges="mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg145" type="bgmix" depart="217.50">
        <route edges="NN_e_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1"/>
    </vehicle>
    <vehicle id="bg146" type="bgmix" depart="219.00">
        <route edges="ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1"/>
    </vehicle>
    <vehicle id="bg147" type="bgmix" depart="220.50">
        <route edges="ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg148" type="bgmix" depart="222.00">
        <route edges="ramp_W_off3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1"/>
    </vehicle>
    <vehicle id="bg149" type="bgmix" depart="223.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge ramp_W_off3 N3_NN3 NN3_NN_e"/>
    </vehicle>
    <vehicle id="bg150" type="bgmix" depart="225.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 N3_NN3 NN3_NN_e"/>
    </vehicle>
    <vehicle id="bg151" type="bgmix" depart="226.50">
        <route edges="SS3_SS2 SS2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 ramp_E_on3"/>
    </vehicle>
    <vehicle id="bg152" type="bgmix" depart="228.00">
        <route edges="SS_e_SS3 SS3_S3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1"/>
    </vehicle>
    <vehicle id="bg153" type="bgmix" depart="229.50">
        <route edges="mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg154" type="bgmix" depart="231.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg155" type="bgmix" depart="232.50">
        <route edges="mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2"/>
    </vehicle>
    <vehicle id="bg156" type="bgmix" depart="234.00">
        <route edges="mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg157" type="bgmix" depart="235.50">
        <route edges="S2_SS2 SS2_SS1 SS1_S1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg158" type="bgmix" depart="237.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg159" type="bgmix" depart="238.50">
        <route edges="NN_w_NN0 NN0_N0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2"/>
    </vehicle>
    <vehicle id="bg160" type="bgmix" depart="240.00">
        <route edges="NN_e_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1"/>
    </vehicle>
    <vehicle id="bg161" type="bgmix" depart="241.50">
        <route edges="mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg162" type="bgmix" depart="243.00">
        <route edges="SS0_SS1 SS1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1"/>
    </vehicle>
    <vehicle id="bg163" type="bgmix" depart="244.50">
        <route edges="NN_e_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3"/>
    </vehicle>
    <vehicle id="bg164" type="bgmix" depart="246.00">
        <route edges="SS3_S3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg165" type="bgmix" depart="247.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge ramp_W_off3"/>
    </vehicle>
    <vehicle id="bg166" type="bgmix" depart="249.00">
        <route edges="mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg167" type="bgmix" depart="250.50">
        <route edges="ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0"/>
    </vehicle>
    <vehicle id="bg168" type="bgmix" depart="252.00">
        <route edges="mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 S2_SS2 SS2_SS3"/>
    </vehicle>
    <vehicle id="bg169" type="bgmix" depart="253.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 S0_SS0 SS0_SS_w"/>
    </vehicle>
    <vehicle id="bg170" type="bgmix" depart="255.00">
        <route edges="mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg171" type="bgmix" depart="256.50">
        <route edges="mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_SS3 SS3_SS_e"/>
    </vehicle>
    <vehicle id="bg172" type="bgmix" depart="258.00">
        <route edges="ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2"/>
    </vehicle>
    <vehicle id="bg173" type="bgmix" depart="259.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0"/>
    </vehicle>
    <vehicle id="bg174" type="bgmix" depart="261.00">
        <route edges="N0_NN0 NN0_NN1 NN1_N1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg175" type="bgmix" depart="262.50">
        <route edges="mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2"/>
    </vehicle>
    <vehicle id="bg176" type="bgmix" depart="264.00">
        <route edges="mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg177" type="bgmix" depart="265.50">
        <route edges="mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg178" type="bgmix" depart="267.00">
        <route edges="mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0"/>
    </vehicle>
    <vehicle id="bg179" type="bgmix" depart="268.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0"/>
    </vehicle>
    <vehicle id="bg180" type="bgmix" depart="270.00">
        <route edges="SS1_S1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg181" type="bgmix" depart="271.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1"/>
    </vehicle>
    <vehicle id="bg182" type="bgmix" depart="273.00">
        <route edges="mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg183" type="bgmix" depart="274.50">
        <route edges="SS1_SS0 SS0_SS_w"/>
    </vehicle>
    <vehicle id="bg184" type="bgmix" depart="276.00">
        <route edges="SS_w_SS0 SS0_S0 S0_N0"/>
    </vehicle>
    <vehicle id="bg185" type="bgmix" depart="277.50">
        <route edges="SS_e_SS3 SS3_S3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 S1_SS1 SS1_SS0 SS0_S0"/>
    </vehicle>
    <vehicle id="bg186" type="bgmix" depart="279.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg187" type="bgmix" depart="280.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2"/>
    </vehicle>
    <vehicle id="bg188" type="bgmix" depart="282.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg189" type="bgmix" depart="283.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1"/>
    </vehicle>
    <vehicle id="bg190" type="bgmix" depart="285.00">
        <route edges="mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg191" type="bgmix" depart="286.50">
        <route edges="SS_w_SS0 SS0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1"/>
    </vehicle>
    <vehicle id="bg192" type="bgmix" depart="288.00">
        <route edges="N2_NN2 NN2_NN3"/>
    </vehicle>
    <vehicle id="bg193" type="bgmix" depart="289.50">
        <route edges="mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg194" type="bgmix" depart="291.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge ramp_W_off3 N3_S3 S3_SS3 SS3_SS_e"/>
    </vehicle>
    <vehicle id="bg195" type="bgmix" depart="292.50">
        <route edges="ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 S0_SS0 SS0_SS1"/>
    </vehicle>
    <vehicle id="bg196" type="bgmix" depart="294.00">
        <route edges="mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg197" type="bgmix" depart="295.50">
        <route edges="mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg198" type="bgmix" depart="297.00">
        <route edges="SS_e_SS3 SS3_S3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg199" type="bgmix" depart="298.50">
        <route edges="mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2"/>
    </vehicle>
    <vehicle id="bg200" type="bgmix" depart="300.00">
        <route edges="NN_e_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg201" type="bgmix" depart="301.50">
        <route edges="mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg202" type="bgmix" depart="303.00">
        <route edges="mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg203" type="bgmix" depart="304.50">
        <route edges="ramp_E_off3 ramp_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg204" type="bgmix" depart="306.00">
        <route edges="NN_w_NN0 NN0_N0 ramp_W_on0"/>
    </vehicle>
    <vehicle id="bg205" type="bgmix" depart="307.50">
        <route edges="mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg206" type="bgmix" depart="309.00">
        <route edges="mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2"/>
    </vehicle>
    <vehicle id="bg207" type="bgmix" depart="310.50">
        <route edges="mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1"/>
    </vehicle>
    <vehicle id="bg208" type="bgmix" depart="312.00">
        <route edges="mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg209" type="bgmix" depart="313.50">
        <route edges="S1_SS1 SS1_SS0 SS0_S0 S0_N0 N0_NN0 NN0_NN_w"/>
    </vehicle>
    <vehicle id="bg210" type="bgmix" depart="315.00">
        <route edges="mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg211" type="bgmix" depart="316.50">
        <route edges="mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_SS3 SS3_SS_e"/>
    </vehicle>
    <vehicle id="bg212" type="bgmix" depart="318.00">
        <route edges="mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 S1_SS1 SS1_SS2"/>
    </vehicle>
    <vehicle id="bg213" type="bgmix" depart="319.50">
        <route edges="mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg214" type="bgmix" depart="321.00">
        <route edges="SS2_S2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg215" type="bgmix" depart="322.50">
        <route edges="mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 ramp_W_on1"/>
    </vehicle>
    <vehicle id="bg216" type="bgmix" depart="324.00">
        <route edges="mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_SS3 SS3_SS_e"/>
    </vehicle>
    <vehicle id="bg217" type="bgmix" depart="325.50">
        <route edges="NN_w_NN0 NN0_N0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1"/>
    </vehicle>
    <vehicle id="bg218" type="bgmix" depart="327.00">
        <route edges="NN_w_NN0 NN0_N0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3"/>
    </vehicle>
    <vehicle id="bg219" type="bgmix" depart="328.50">
        <route edges="mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg220" type="bgmix" depart="330.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg221" type="bgmix" depart="331.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg222" type="bgmix" depart="333.00">
        <route edges="ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2"/>
    </vehicle>
    <vehicle id="bg223" type="bgmix" depart="334.50">
        <route edges="mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0"/>
    </vehicle>
    <vehicle id="bg224" type="bgmix" depart="336.00">
        <route edges="NN0_NN1 NN1_N1 N1_S1 S1_SS1"/>
    </vehicle>
    <vehicle id="bg225" type="bgmix" depart="337.50">
        <route edges="S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg226" type="bgmix" depart="339.00">
        <route edges="NN1_NN2 NN2_N2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2"/>
    </vehicle>
    <vehicle id="bg227" type="bgmix" depart="340.50">
        <route edges="mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 N2_NN2 NN2_NN3 NN3_N3 N3_S3"/>
    </vehicle>
    <vehicle id="bg228" type="bgmix" depart="342.00">
        <route edges="SS2_SS1 SS1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2"/>
    </vehicle>
    <vehicle id="bg229" type="bgmix" depart="343.50">
        <route edges="mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg230" type="bgmix" depart="345.00">
        <route edges="mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2"/>
    </vehicle>
    <vehicle id="bg231" type="bgmix" depart="346.50">
        <route edges="mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg232" type="bgmix" depart="348.00">
        <route edges="NN_e_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3"/>
    </vehicle>
    <vehicle id="bg233" type="bgmix" depart="349.50">
        <route edges="mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg234" type="bgmix" depart="351.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg235" type="bgmix" depart="352.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg236" type="bgmix" depart="354.00">
        <route edges="mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg237" type="bgmix" depart="355.50">
        <route edges="mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1"/>
    </vehicle>
    <vehicle id="bg238" type="bgmix" depart="357.00">
        <route edges="mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg239" type="bgmix" depart="358.50">
        <route edges="mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0"/>
    </vehicle>
    <vehicle id="bg240" type="bgmix" depart="360.00">
        <route edges="mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg241" type="bgmix" depart="361.50">
        <route edges="mw_W_start_W_off3-AddedOffRampEdge ramp_W_off3 N3_S3 S3_SS3 SS3_SS_e SS_e_SS3 SS3_S3"/>
    </vehicle>
    <vehicle id="bg242" type="bgmix" depart="363.00">
        <route edges="NN3_N3 N3_S3 ramp_E_on3 mw_E_on3_E_end-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg243" type="bgmix" depart="364.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg244" type="bgmix" depart="366.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3"/>
    </vehicle>
    <vehicle id="bg245" type="bgmix" depart="367.50">
        <route edges="mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_NN2 NN2_NN1 NN1_N1"/>
    </vehicle>
    <vehicle id="bg246" type="bgmix" depart="369.00">
        <route edges="mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN_w"/>
    </vehicle>
    <vehicle id="bg247" type="bgmix" depart="370.50">
        <route edges="NN1_N1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg248" type="bgmix" depart="372.00">
        <route edges="N3_S3 S3_SS3 SS3_SS2 SS2_S2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 ramp_W_on1"/>
    </vehicle>
    <vehicle id="bg249" type="bgmix" depart="373.50">
        <route edges="SS_w_SS0 SS0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 N3_NN3"/>
    </vehicle>
    <vehicle id="bg250" type="bgmix" depart="375.00">
        <route edges="SS1_SS0 SS0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3"/>
    </vehicle>
    <vehicle id="bg251" type="bgmix" depart="376.50">
        <route edges="SS_e_SS3 SS3_S3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2"/>
    </vehicle>
    <vehicle id="bg252" type="bgmix" depart="378.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg253" type="bgmix" depart="379.50">
        <route edges="mw_E_off1_E_on1"/>
    </vehicle>
    <vehicle id="bg254" type="bgmix" depart="381.00">
        <route edges="ramp_W_off2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg255" type="bgmix" depart="382.50">
        <route edges="mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 S1_SS1 SS1_SS2"/>
    </vehicle>
    <vehicle id="bg256" type="bgmix" depart="384.00">
        <route edges="NN2_N2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg257" type="bgmix" depart="385.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1"/>
    </vehicle>
    <vehicle id="bg258" type="bgmix" depart="387.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 N3_NN3 NN3_NN_e"/>
    </vehicle>
    <vehicle id="bg259" type="bgmix" depart="388.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg260" type="bgmix" depart="390.00">
        <route edges="mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg261" type="bgmix" depart="391.50">
        <route edges="mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 ramp_W_on1"/>
    </vehicle>
    <vehicle id="bg262" type="bgmix" depart="393.00">
        <route edges="SS_w_SS0 SS0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 N3_NN3 NN3_NN2"/>
    </vehicle>
    <vehicle id="bg263" type="bgmix" depart="394.50">
        <route edges="mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg264" type="bgmix" depart="396.00">
        <route edges="NN_e_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1"/>
    </vehicle>
    <vehicle id="bg265" type="bgmix" depart="397.50">
        <route edges="NN_e_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg266" type="bgmix" depart="399.00">
        <route edges="mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg267" type="bgmix" depart="400.50">
        <route edges="SS2_SS1 SS1_S1 S1_N1 ramp_W_on1"/>
    </vehicle>
    <vehicle id="bg268" type="bgmix" depart="402.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg269" type="bgmix" depart="403.50">
        <route edges="SS_w_SS0 SS0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2"/>
    </vehicle>
    <vehicle id="bg270" type="bgmix" depart="405.00">
        <route edges="S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg271" type="bgmix" depart="406.50">
        <route edges="mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 S2_SS2 SS2_SS3 SS3_S3"/>
    </vehicle>
    <vehicle id="bg272" type="bgmix" depart="408.00">
        <route edges="SS0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg273" type="bgmix" depart="409.50">
        <route edges="mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg274" type="bgmix" depart="411.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge ramp_W_off3 N3_S3 S3_SS3 SS3_SS_e"/>
    </vehicle>
    <vehicle id="bg275" type="bgmix" depart="412.50">
        <route edges="NN0_NN1 NN1_N1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg276" type="bgmix" depart="414.00">
        <route edges="NN_e_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1"/>
    </vehicle>
    <vehicle id="bg277" type="bgmix" depart="415.50">
        <route edges="mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg278" type="bgmix" depart="417.00">
        <route edges="mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_SS2 SS2_SS1 SS1_S1 S1_N1"/>
    </vehicle>
    <vehicle id="bg279" type="bgmix" depart="418.50">
        <route edges="ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg280" type="bgmix" depart="420.00">
        <route edges="mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_NN1 NN1_NN0 NN0_N0"/>
    </vehicle>
    <vehicle id="bg281" type="bgmix" depart="421.50">
        <route edges="SS2_SS1 SS1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2"/>
    </vehicle>
    <vehicle id="bg282" type="bgmix" depart="423.00">
        <route edges="mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 S0_SS0 SS0_SS_w"/>
    </vehicle>
    <vehicle id="bg283" type="bgmix" depart="424.50">
        <route edges="mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg284" type="bgmix" depart="426.00">
        <route edges="mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg285" type="bgmix" depart="427.50">
        <route edges="ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 ramp_W_on1"/>
    </vehicle>
    <vehicle id="bg286" type="bgmix" depart="429.00">
        <route edges="mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 N3_NN3"/>
    </vehicle>
    <vehicle id="bg287" type="bgmix" depart="430.50">
        <route edges="mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2"/>
    </vehicle>
    <vehicle id="bg288" type="bgmix" depart="432.00">
        <route edges="mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg289" type="bgmix" depart="433.50">
        <route edges="N3_S3 ramp_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg290" type="bgmix" depart="435.00">
        <route edges="ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg291" type="bgmix" depart="436.50">
        <route edges="mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg292" type="bgmix" depart="438.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1"/>
    </vehicle>
    <vehicle id="bg293" type="bgmix" depart="439.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 N2_NN2 NN2_NN3 NN3_N3 N3_S3"/>
    </vehicle>
    <vehicle id="bg294" type="bgmix" depart="441.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2"/>
    </vehicle>
    <vehicle id="bg295" type="bgmix" depart="442.50">
        <route edges="mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg296" type="bgmix" depart="444.00">
        <route edges="mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg297" type="bgmix" depart="445.50">
        <route edges="mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg298" type="bgmix" depart="447.00">
        <route edges="mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg299" type="bgmix" depart="448.50">
        <route edges="mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2"/>
    </vehicle>
    <vehicle id="bg300" type="bgmix" depart="450.00">
        <route edges="mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 S0_SS0 SS0_SS1"/>
    </vehicle>
    <vehicle id="bg301" type="bgmix" depart="451.50">
        <route edges="mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2"/>
    </vehicle>
    <vehicle id="bg302" type="bgmix" depart="453.00">
        <route edges="ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg303" type="bgmix" depart="454.50">
        <route edges="NN0_NN1 NN1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg304" type="bgmix" depart="456.00">
        <route edges="N0_NN0 NN0_NN1 NN1_N1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_SS2 SS2_SS1"/>
    </vehicle>
    <vehicle id="bg305" type="bgmix" depart="457.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2"/>
    </vehicle>
    <vehicle id="bg306" type="bgmix" depart="459.00">
        <route edges="mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3"/>
    </vehicle>
    <vehicle id="bg307" type="bgmix" depart="460.50">
        <route edges="NN1_N1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_SS3 SS3_SS_e"/>
    </vehicle>
    <vehicle id="bg308" type="bgmix" depart="462.00">
        <route edges="NN_w_NN0 NN0_N0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 N3_NN3 NN3_NN_e"/>
    </vehicle>
    <vehicle id="bg309" type="bgmix" depart="463.50">
        <route edges="mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2"/>
    </vehicle>
    <vehicle id="bg310" type="bgmix" depart="465.00">
        <route edges="S0_N0 N0_NN0 NN0_NN1 NN1_N1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2"/>
    </vehicle>
    <vehicle id="bg311" type="bgmix" depart="466.50">
        <route edges="mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_SS3"/>
    </vehicle>
    <vehicle id="bg312" type="bgmix" depart="468.00">
        <route edges="S1_SS1 SS1_SS0 SS0_S0 S0_N0 ramp_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg313" type="bgmix" depart="469.50">
        <route edges="mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0"/>
    </vehicle>
    <vehicle id="bg314" type="bgmix" depart="471.00">
        <route edges="S0_N0 N0_NN0 NN0_NN1 NN1_N1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg315" type="bgmix" depart="472.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 ramp_W_on0"/>
    </vehicle>
    <vehicle id="bg316" type="bgmix" depart="474.00">
        <route edges="mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3"/>
    </vehicle>
    <vehicle id="bg317" type="bgmix" depart="475.50">
        <route edges="ramp_W_off2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1"/>
    </vehicle>
    <vehicle id="bg318" type="bgmix" depart="477.00">
        <route edges="NN1_NN2 NN2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg319" type="bgmix" depart="478.50">
        <route edges="S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg320" type="bgmix" depart="480.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge ramp_E_off0 S0_N0"/>
    </vehicle>
    <vehicle id="bg321" type="bgmix" depart="481.50">
        <route edges="N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_NN2"/>
    </vehicle>
    <vehicle id="bg322" type="bgmix" depart="483.00">
        <route edges="mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg323" type="bgmix" depart="484.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge ramp_E_off0 S0_SS0 SS0_SS_w"/>
    </vehicle>
    <vehicle id="bg324" type="bgmix" depart="486.00">
        <route edges="mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN_w"/>
    </vehicle>
    <vehicle id="bg325" type="bgmix" depart="487.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2"/>
    </vehicle>
    <vehicle id="bg326" type="bgmix" depart="489.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1"/>
    </vehicle>
    <vehicle id="bg327" type="bgmix" depart="490.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg328" type="bgmix" depart="492.00">
        <route edges="mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0"/>
    </vehicle>
    <vehicle id="bg329" type="bgmix" depart="493.50">
        <route edges="NN3_NN2 NN2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1"/>
    </vehicle>
    <vehicle id="bg330" type="bgmix" depart="495.00">
        <route edges="NN_w_NN0 NN0_N0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3"/>
    </vehicle>
    <vehicle id="bg331" type="bgmix" depart="496.50">
        <route edges="ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2"/>
    </vehicle>
    <vehicle id="bg332" type="bgmix" depart="498.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg333" type="bgmix" depart="499.50">
        <route edges="mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1"/>
    </vehicle>
    <vehicle id="bg334" type="bgmix" depart="501.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge ramp_W_off3 N3_S3 S3_SS3 SS3_SS2 SS2_S2 S2_N2"/>
    </vehicle>
    <vehicle id="bg335" type="bgmix" depart="502.50">
        <route edges="mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg336" type="bgmix" depart="504.00">
        <route edges="mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_SS3"/>
    </vehicle>
    <vehicle id="bg337" type="bgmix" depart="505.50">
        <route edges="mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg338" type="bgmix" depart="507.00">
        <route edges="NN0_NN1 NN1_N1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3"/>
    </vehicle>
    <vehicle id="bg339" type="bgmix" depart="508.50">
        <route edges="mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg340" type="bgmix" depart="510.00">
        <route edges="mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN_w"/>
    </vehicle>
    <vehicle id="bg341" type="bgmix" depart="511.50">
        <route edges="mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg342" type="bgmix" depart="513.00">
        <route edges="mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg343" type="bgmix" depart="514.50">
        <route edges="ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg344" type="bgmix" depart="516.00">
        <route edges="NN_e_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg345" type="bgmix" depart="517.50">
        <route edges="mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg346" type="bgmix" depart="519.00">
        <route edges="S0_N0 N0_NN0 NN0_NN1 NN1_N1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg347" type="bgmix" depart="520.50">
        <route edges="ramp_E_off1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 S0_SS0 SS0_SS_w"/>
    </vehicle>
    <vehicle id="bg348" type="bgmix" depart="522.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_NN2 NN2_NN3"/>
    </vehicle>
    <vehicle id="bg349" type="bgmix" depart="523.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3"/>
    </vehicle>
    <vehicle id="bg350" type="bgmix" depart="525.00">
        <route edges="mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN_w"/>
    </vehicle>
    <vehicle id="bg351" type="bgmix" depart="526.50">
        <route edges="ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg352" type="bgmix" depart="528.00">
        <route edges="NN_w_NN0 NN0_N0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg353" type="bgmix" depart="529.50">
        <route edges="mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg354" type="bgmix" depart="531.00">
        <route edges="ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg355" type="bgmix" depart="532.50">
        <route edges="mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 ramp_E_on2"/>
    </vehicle>
    <vehicle id="bg356" type="bgmix" depart="534.00">
        <route edges="mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg357" type="bgmix" depart="535.50">
        <route edges="ramp_E_off0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1"/>
    </vehicle>
    <vehicle id="bg358" type="bgmix" depart="537.00">
        <route edges="ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2"/>
    </vehicle>
    <vehicle id="bg359" type="bgmix" depart="538.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg360" type="bgmix" depart="540.00">
        <route edges="mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg361" type="bgmix" depart="541.50">
        <route edges="mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg362" type="bgmix" depart="543.00">
        <route edges="NN_e_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg363" type="bgmix" depart="544.50">
        <route edges="NN1_NN2 NN2_N2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg364" type="bgmix" depart="546.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg365" type="bgmix" depart="547.50">
        <route edges="ramp_E_off0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 ramp_E_on3"/>
    </vehicle>
    <vehicle id="bg366" type="bgmix" depart="549.00">
        <route edges="mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg367" type="bgmix" depart="550.50">
        <route edges="mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_SS1 SS1_SS2"/>
    </vehicle>
    <vehicle id="bg368" type="bgmix" depart="552.00">
        <route edges="ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 S0_SS0 SS0_SS_w"/>
    </vehicle>
    <vehicle id="bg369" type="bgmix" depart="553.50">
        <route edges="mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0"/>
    </vehicle>
    <vehicle id="bg370" type="bgmix" depart="555.00">
        <route edges="NN1_NN2 NN2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN1 NN1_N1"/>
    </vehicle>
    <vehicle id="bg371" type="bgmix" depart="556.50">
        <route edges="SS_w_SS0 SS0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg372" type="bgmix" depart="558.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 S2_SS2 SS2_SS3"/>
    </vehicle>
    <vehicle id="bg373" type="bgmix" depart="559.50">
        <route edges="NN1_NN2 NN2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg374" type="bgmix" depart="561.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg375" type="bgmix" depart="562.50">
        <route edges="ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg376" type="bgmix" depart="564.00">
        <route edges="SS0_S0 ramp_E_on0"/>
    </vehicle>
    <vehicle id="bg377" type="bgmix" depart="565.50">
        <route edges="mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg378" type="bgmix" depart="567.00">
        <route edges="mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 S0_SS0 SS0_SS1 SS1_S1"/>
    </vehicle>
    <vehicle id="bg379" type="bgmix" depart="568.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1"/>
    </vehicle>
    <vehicle id="bg380" type="bgmix" depart="570.00">
        <route edges="mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0"/>
    </vehicle>
    <vehicle id="bg381" type="bgmix" depart="571.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge ramp_E_off0 S0_N0 N0_NN0 NN0_NN_w"/>
    </vehicle>
    <vehicle id="bg382" type="bgmix" depart="573.00">
        <route edges="mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg383" type="bgmix" depart="574.50">
        <route edges="SS0_SS1"/>
    </vehicle>
    <vehicle id="bg384" type="bgmix" depart="576.00">
        <route edges="mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0"/>
    </vehicle>
    <vehicle id="bg385" type="bgmix" depart="577.50">
        <route edges="NN0_NN1 NN1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg386" type="bgmix" depart="579.00">
        <route edges="N3_NN3 NN3_NN_e NN_e_NN3 NN3_N3 N3_S3 ramp_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg387" type="bgmix" depart="580.50">
        <route edges="NN1_N1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1"/>
    </vehicle>
    <vehicle id="bg388" type="bgmix" depart="582.00">
        <route edges="ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3"/>
    </vehicle>
    <vehicle id="bg389" type="bgmix" depart="583.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1"/>
    </vehicle>
    <vehicle id="bg390" type="bgmix" depart="585.00">
        <route edges="mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 N1_NN1 NN1_NN0"/>
    </vehicle>
    <vehicle id="bg391" type="bgmix" depart="586.50">
        <route edges="mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2"/>
    </vehicle>
    <vehicle id="bg392" type="bgmix" depart="588.00">
        <route edges="N1_S1 S1_SS1 SS1_SS0 SS0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg393" type="bgmix" depart="589.50">
        <route edges="mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg394" type="bgmix" depart="591.00">
        <route edges="mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN_w"/>
    </vehicle>
    <vehicle id="bg395" type="bgmix" depart="592.50">
        <route edges="mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0"/>
    </vehicle>
    <vehicle id="bg396" type="bgmix" depart="594.00">
        <route edges="ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN_w"/>
    </vehicle>
    <vehicle id="bg397" type="bgmix" depart="595.50">
        <route edges="SS2_SS3 SS3_S3 ramp_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg398" type="bgmix" depart="597.00">
        <route edges="S1_SS1 SS1_SS0 SS0_S0 S0_N0"/>
    </vehicle>
    <vehicle id="bg399" type="bgmix" depart="598.50">
        <route edges="mw_E_start_E_off0-AddedOffRampEdge ramp_E_off0 S0_SS0 SS0_SS_w"/>
    </vehicle>
    <vehicle id="bg400" type="bgmix" depart="600.00">
        <route edges="ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 N2_NN2"/>
    </vehicle>
    <vehicle id="bg401" type="bgmix" depart="601.50">
        <route edges="mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg402" type="bgmix" depart="603.00">
        <route edges="mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg403" type="bgmix" depart="604.50">
        <route edges="NN_e_NN3 NN3_N3 N3_S3 ramp_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg404" type="bgmix" depart="606.00">
        <route edges="ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0"/>
    </vehicle>
    <vehicle id="bg405" type="bgmix" depart="607.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1"/>
    </vehicle>
    <vehicle id="bg406" type="bgmix" depart="609.00">
        <route edges="NN0_NN1 NN1_N1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg407" type="bgmix" depart="610.50">
        <route edges="SS2_SS1 SS1_S1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg408" type="bgmix" depart="612.00">
        <route edges="mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg409" type="bgmix" depart="613.50">
        <route edges="mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 N3_NN3 NN3_NN_e"/>
    </vehicle>
    <vehicle id="bg410" type="bgmix" depart="615.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg411" type="bgmix" depart="616.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 N3_NN3 NN3_NN_e"/>
    </vehicle>
    <vehicle id="bg412" type="bgmix" depart="618.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3"/>
    </vehicle>
    <vehicle id="bg413" type="bgmix" depart="619.50">
        <route edges="mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_SS3 SS3_SS_e"/>
    </vehicle>
    <vehicle id="bg414" type="bgmix" depart="621.00">
        <route edges="SS_w_SS0 SS0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3"/>
    </vehicle>
    <vehicle id="bg415" type="bgmix" depart="622.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0"/>
    </vehicle>
    <vehicle id="bg416" type="bgmix" depart="624.00">
        <route edges="mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_SS3 SS3_SS2"/>
    </vehicle>
    <vehicle id="bg417" type="bgmix" depart="625.50">
        <route edges="mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0"/>
    </vehicle>
    <vehicle id="bg418" type="bgmix" depart="627.00">
        <route edges="mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_SS3 SS3_SS2"/>
    </vehicle>
    <vehicle id="bg419" type="bgmix" depart="628.50">
        <route edges="NN1_NN2 NN2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg420" type="bgmix" depart="630.00">
        <route edges="ramp_E_off2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg421" type="bgmix" depart="631.50">
        <route edges="mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN1"/>
    </vehicle>
    <vehicle id="bg422" type="bgmix" depart="633.00">
        <route edges="S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN_w"/>
    </vehicle>
    <vehicle id="bg423" type="bgmix" depart="634.50">
        <route edges="NN_e_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_NN1 NN1_NN0 NN0_N0"/>
    </vehicle>
    <vehicle id="bg424" type="bgmix" depart="636.00">
        <route edges="mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3"/>
    </vehicle>
    <vehicle id="bg425" type="bgmix" depart="637.50">
        <route edges="SS2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg426" type="bgmix" depart="639.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 N2_NN2 NN2_NN3 NN3_N3 N3_S3"/>
    </vehicle>
    <vehicle id="bg427" type="bgmix" depart="640.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 N1_NN1 NN1_NN2 NN2_N2 N2_S2"/>
    </vehicle>
    <vehicle id="bg428" type="bgmix" depart="642.00">
        <route edges="SS1_SS0 SS0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_SS3 SS3_SS_e"/>
    </vehicle>
    <vehicle id="bg429" type="bgmix" depart="643.50">
        <route edges="mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg430" type="bgmix" depart="645.00">
        <route edges="mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0"/>
    </vehicle>
    <vehicle id="bg431" type="bgmix" depart="646.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2"/>
    </vehicle>
    <vehicle id="bg432" type="bgmix" depart="648.00">
        <route edges="mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg433" type="bgmix" depart="649.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge ramp_W_off3 N3_S3 S3_SS3 SS3_SS_e"/>
    </vehicle>
    <vehicle id="bg434" type="bgmix" depart="651.00">
        <route edges="mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg435" type="bgmix" depart="652.50">
        <route edges="ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg436" type="bgmix" depart="654.00">
        <route edges="SS_w_SS0 SS0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3"/>
    </vehicle>
    <vehicle id="bg437" type="bgmix" depart="655.50">
        <route edges="NN2_NN1 NN1_N1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg438" type="bgmix" depart="657.00">
        <route edges="SS_e_SS3 SS3_S3 S3_N3 N3_NN3 NN3_NN_e"/>
    </vehicle>
    <vehicle id="bg439" type="bgmix" depart="658.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg440" type="bgmix" depart="660.00">
        <route edges="mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN_w"/>
    </vehicle>
    <vehicle id="bg441" type="bgmix" depart="661.50">
        <route edges="mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_SS2"/>
    </vehicle>
    <vehicle id="bg442" type="bgmix" depart="663.00">
        <route edges="mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3"/>
    </vehicle>
    <vehicle id="bg443" type="bgmix" depart="664.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge ramp_W_off3 N3_S3"/>
    </vehicle>
    <vehicle id="bg444" type="bgmix" depart="666.00">
        <route edges="S0_SS0 SS0_SS1 SS1_SS2"/>
    </vehicle>
    <vehicle id="bg445" type="bgmix" depart="667.50">
        <route edges="mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3"/>
    </vehicle>
    <vehicle id="bg446" type="bgmix" depart="669.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge ramp_E_off0 S0_N0 ramp_W_on0 mw_W_on0_W_end-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg447" type="bgmix" depart="670.50">
        <route edges="mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1"/>
    </vehicle>
    <vehicle id="bg448" type="bgmix" depart="672.00">
        <route edges="mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2"/>
    </vehicle>
    <vehicle id="bg449" type="bgmix" depart="673.50">
        <route edges="mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_SS2"/>
    </vehicle>
    <vehicle id="bg450" type="bgmix" depart="675.00">
        <route edges="ramp_E_off0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 ramp_E_on2"/>
    </vehicle>
    <vehicle id="bg451" type="bgmix" depart="676.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg452" type="bgmix" depart="678.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_SS3"/>
    </vehicle>
    <vehicle id="bg453" type="bgmix" depart="679.50">
        <route edges="NN_e_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg454" type="bgmix" depart="681.00">
        <route edges="mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_NN2 NN2_NN3 NN3_N3"/>
    </vehicle>
    <vehicle id="bg455" type="bgmix" depart="682.50">
        <route edges="mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0"/>
    </vehicle>
    <vehicle id="bg456" type="bgmix" depart="684.00">
        <route edges="mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg457" type="bgmix" depart="685.50">
        <route edges="NN_e_NN3 NN3_N3 N3_S3 ramp_E_on3 mw_E_on3_E_end-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg458" type="bgmix" depart="687.00">
        <route edges="S0_SS0 SS0_SS1 SS1_S1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0"/>
    </vehicle>
    <vehicle id="bg459" type="bgmix" depart="688.50">
        <route edges="ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1"/>
    </vehicle>
    <vehicle id="bg460" type="bgmix" depart="690.00">
        <route edges="mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg461" type="bgmix" depart="691.50">
        <route edges="SS_w_SS0 SS0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg462" type="bgmix" depart="693.00">
        <route edges="N0_NN0 NN0_NN1 NN1_N1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg463" type="bgmix" depart="694.50">
        <route edges="NN3_NN2 NN2_N2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 N3_NN3 NN3_NN_e NN_e_NN3 NN3_N3 N3_S3"/>
    </vehicle>
    <vehicle id="bg464" type="bgmix" depart="696.00">
        <route edges="mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3"/>
    </vehicle>
    <vehicle id="bg465" type="bgmix" depart="697.50">
        <route edges="SS_w_SS0 SS0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 N1_NN1 NN1_NN2 NN2_N2 N2_S2"/>
    </vehicle>
    <vehicle id="bg466" type="bgmix" depart="699.00">
        <route edges="mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 N3_NN3 NN3_NN_e"/>
    </vehicle>
    <vehicle id="bg467" type="bgmix" depart="700.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 N3_NN3 NN3_NN_e"/>
    </vehicle>
    <vehicle id="bg468" type="bgmix" depart="702.00">
        <route edges="SS1_S1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0"/>
    </vehicle>
    <vehicle id="bg469" type="bgmix" depart="703.50">
        <route edges="SS3_S3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1"/>
    </vehicle>
    <vehicle id="bg470" type="bgmix" depart="705.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0"/>
    </vehicle>
    <vehicle id="bg471" type="bgmix" depart="706.50">
        <route edges="S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_SS1 SS1_SS2"/>
    </vehicle>
    <vehicle id="bg472" type="bgmix" depart="708.00">
        <route edges="mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2"/>
    </vehicle>
    <vehicle id="bg473" type="bgmix" depart="709.50">
        <route edges="S2_N2 N2_NN2 NN2_NN3 NN3_N3 N3_S3 ramp_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg474" type="bgmix" depart="711.00">
        <route edges="mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg475" type="bgmix" depart="712.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1"/>
    </vehicle>
    <vehicle id="bg476" type="bgmix" depart="714.00">
        <route edges="mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2"/>
    </vehicle>
    <vehicle id="bg477" type="bgmix" depart="715.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3"/>
    </vehicle>
    <vehicle id="bg478" type="bgmix" depart="717.00">
        <route edges="mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg479" type="bgmix" depart="718.50">
        <route edges="mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 S2_SS2 SS2_SS1 SS1_S1 S1_N1"/>
    </vehicle>
    <vehicle id="bg480" type="bgmix" depart="720.00">
        <route edges="mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_SS3 SS3_SS2"/>
    </vehicle>
    <vehicle id="bg481" type="bgmix" depart="721.50">
        <route edges="N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg482" type="bgmix" depart="723.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1"/>
    </vehicle>
    <vehicle id="bg483" type="bgmix" depart="724.50">
        <route edges="mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_NN1 NN1_NN0"/>
    </vehicle>
    <vehicle id="bg484" type="bgmix" depart="726.00">
        <route edges="ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2"/>
    </vehicle>
    <vehicle id="bg485" type="bgmix" depart="727.50">
        <route edges="mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0"/>
    </vehicle>
    <vehicle id="bg486" type="bgmix" depart="729.00">
        <route edges="mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0"/>
    </vehicle>
    <vehicle id="bg487" type="bgmix" depart="730.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 ramp_E_on2"/>
    </vehicle>
    <vehicle id="bg488" type="bgmix" depart="732.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 ramp_E_on2"/>
    </vehicle>
    <vehicle id="bg489" type="bgmix" depart="733.50">
        <route edges="ramp_E_off3 ramp_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg490" type="bgmix" depart="735.00">
        <route edges="N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg491" type="bgmix" depart="736.50">
        <route edges="mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg492" type="bgmix" depart="738.00">
        <route edges="SS_e_SS3 SS3_S3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1"/>
    </vehicle>
    <vehicle id="bg493" type="bgmix" depart="739.50">
        <route edges="mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1"/>
    </vehicle>
    <vehicle id="bg494" type="bgmix" depart="741.00">
        <route edges="mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0"/>
    </vehicle>
    <vehicle id="bg495" type="bgmix" depart="742.50">
        <route edges="SS1_SS0 SS0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg496" type="bgmix" depart="744.00">
        <route edges="S1_N1 N1_NN1 NN1_NN2 NN2_N2"/>
    </vehicle>
    <vehicle id="bg497" type="bgmix" depart="745.50">
        <route edges="mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2"/>
    </vehicle>
    <vehicle id="bg498" type="bgmix" depart="747.00">
        <route edges="ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2"/>
    </vehicle>
    <vehicle id="bg499" type="bgmix" depart="748.50">
        <route edges="mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_SS2 SS2_SS3 SS3_S3"/>
    </vehicle>
    <vehicle id="bg500" type="bgmix" depart="750.00">
        <route edges="mw_W_on3_W_off2"/>
    </vehicle>
    <vehicle id="bg501" type="bgmix" depart="751.50">
        <route edges="NN2_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg502" type="bgmix" depart="753.00">
        <route edges="mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1"/>
    </vehicle>
    <vehicle id="bg503" type="bgmix" depart="754.50">
        <route edges="mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0"/>
    </vehicle>
    <vehicle id="bg504" type="bgmix" depart="756.00">
        <route edges="SS_w_SS0 SS0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2"/>
    </vehicle>
    <vehicle id="bg505" type="bgmix" depart="757.50">
        <route edges="NN_w_NN0 NN0_N0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1"/>
    </vehicle>
    <vehicle id="bg506" type="bgmix" depart="759.00">
        <route edges="mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1"/>
    </vehicle>
    <vehicle id="bg507" type="bgmix" depart="760.50">
        <route edges="mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN_w"/>
    </vehicle>
    <vehicle id="bg508" type="bgmix" depart="762.00">
        <route edges="N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg509" type="bgmix" depart="763.50">
        <route edges="mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_SS2 SS2_SS1 SS1_S1"/>
    </vehicle>
    <vehicle id="bg510" type="bgmix" depart="765.00">
        <route edges="mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_SS3 SS3_SS_e"/>
    </vehicle>
    <vehicle id="bg511" type="bgmix" depart="766.50">
        <route edges="SS_w_SS0 SS0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1"/>
    </vehicle>
    <vehicle id="bg512" type="bgmix" depart="768.00">
        <route edges="SS0_SS1 SS1_S1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1"/>
    </vehicle>
    <vehicle id="bg513" type="bgmix" depart="769.50">
        <route edges="mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1"/>
    </vehicle>
    <vehicle id="bg514" type="bgmix" depart="771.00">
        <route edges="mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3"/>
    </vehicle>
    <vehicle id="bg515" type="bgmix" depart="772.50">
        <route edges="ramp_W_off3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1"/>
    </vehicle>
    <vehicle id="bg516" type="bgmix" depart="774.00">
        <route edges="mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg517" type="bgmix" depart="775.50">
        <route edges="ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg518" type="bgmix" depart="777.00">
        <route edges="ramp_E_off2 S2_SS2 SS2_SS3 SS3_S3"/>
    </vehicle>
    <vehicle id="bg519" type="bgmix" depart="778.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg520" type="bgmix" depart="780.00">
        <route edges="mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1"/>
    </vehicle>
    <vehicle id="bg521" type="bgmix" depart="781.50">
        <route edges="SS1_SS0 SS0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg522" type="bgmix" depart="783.00">
        <route edges="mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg523" type="bgmix" depart="784.50">
        <route edges="ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2"/>
    </vehicle>
    <vehicle id="bg524" type="bgmix" depart="786.00">
        <route edges="mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 N1_NN1 NN1_NN0 NN0_N0"/>
    </vehicle>
    <vehicle id="bg525" type="bgmix" depart="787.50">
        <route edges="mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3"/>
    </vehicle>
    <vehicle id="bg526" type="bgmix" depart="789.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 ramp_E_on2"/>
    </vehicle>
    <vehicle id="bg527" type="bgmix" depart="790.50">
        <route edges="mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg528" type="bgmix" depart="792.00">
        <route edges="mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg529" type="bgmix" depart="793.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3"/>
    </vehicle>
    <vehicle id="bg530" type="bgmix" depart="795.00">
        <route edges="mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2"/>
    </vehicle>
    <vehicle id="bg531" type="bgmix" depart="796.50">
        <route edges="mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg532" type="bgmix" depart="798.00">
        <route edges="mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg533" type="bgmix" depart="799.50">
        <route edges="mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg534" type="bgmix" depart="801.00">
        <route edges="mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3"/>
    </vehicle>
    <vehicle id="bg535" type="bgmix" depart="802.50">
        <route edges="S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg536" type="bgmix" depart="804.00">
        <route edges="mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg537" type="bgmix" depart="805.50">
        <route edges="ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN1"/>
    </vehicle>
    <vehicle id="bg538" type="bgmix" depart="807.00">
        <route edges="N3_S3 S3_SS3 SS3_SS2 SS2_SS1"/>
    </vehicle>
    <vehicle id="bg539" type="bgmix" depart="808.50">
        <route edges="mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg540" type="bgmix" depart="810.00">
        <route edges="SS_w_SS0 SS0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 N2_NN2 NN2_NN3"/>
    </vehicle>
    <vehicle id="bg541" type="bgmix" depart="811.50">
        <route edges="N3_NN3 NN3_NN2 NN2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg542" type="bgmix" depart="813.00">
        <route edges="mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg543" type="bgmix" depart="814.50">
        <route edges="mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg544" type="bgmix" depart="816.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1"/>
    </vehicle>
    <vehicle id="bg545" type="bgmix" depart="817.50">
        <route edges="mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1"/>
    </vehicle>
    <vehicle id="bg546" type="bgmix" depart="819.00">
        <route edges="S0_SS0 SS0_SS1 SS1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 ramp_E_on3"/>
    </vehicle>
    <vehicle id="bg547" type="bgmix" depart="820.50">
        <route edges="mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0"/>
    </vehicle>
    <vehicle id="bg548" type="bgmix" depart="822.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 N2_NN2"/>
    </vehicle>
    <vehicle id="bg549" type="bgmix" depart="823.50">
        <route edges="mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2"/>
    </vehicle>
    <vehicle id="bg550" type="bgmix" depart="825.00">
        <route edges="mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 ramp_W_on1"/>
    </vehicle>
    <vehicle id="bg551" type="bgmix" depart="826.50">
        <route edges="SS_e_SS3 SS3_S3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1"/>
    </vehicle>
    <vehicle id="bg552" type="bgmix" depart="828.00">
        <route edges="NN_e_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg553" type="bgmix" depart="829.50">
        <route edges="mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg554" type="bgmix" depart="831.00">
        <route edges="mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg555" type="bgmix" depart="832.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2"/>
    </vehicle>
    <vehicle id="bg556" type="bgmix" depart="834.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg557" type="bgmix" depart="835.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 S1_SS1 SS1_SS2"/>
    </vehicle>
    <vehicle id="bg558" type="bgmix" depart="837.00">
        <route edges="mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg559" type="bgmix" depart="838.50">
        <route edges="SS_w_SS0 SS0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg560" type="bgmix" depart="840.00">
        <route edges="NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2"/>
    </vehicle>
    <vehicle id="bg561" type="bgmix" depart="841.50">
        <route edges="mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg562" type="bgmix" depart="843.00">
        <route edges="N1_NN1 NN1_NN0 NN0_N0 ramp_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg563" type="bgmix" depart="844.50">
        <route edges="N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg564" type="bgmix" depart="846.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge ramp_E_off0 S0_N0 N0_NN0 NN0_NN_w"/>
    </vehicle>
    <vehicle id="bg565" type="bgmix" depart="847.50">
        <route edges="mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg566" type="bgmix" depart="849.00">
        <route edges="S2_SS2 SS2_SS3 SS3_S3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2"/>
    </vehicle>
    <vehicle id="bg567" type="bgmix" depart="850.50">
        <route edges="mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2"/>
    </vehicle>
    <vehicle id="bg568" type="bgmix" depart="852.00">
        <route edges="mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 S0_SS0 SS0_SS_w"/>
    </vehicle>
    <vehicle id="bg569" type="bgmix" depart="853.50">
        <route edges="mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg570" type="bgmix" depart="855.00">
        <route edges="mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg571" type="bgmix" depart="856.50">
        <route edges="mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN_w"/>
    </vehicle>
    <vehicle id="bg572" type="bgmix" depart="858.00">
        <route edges="mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg573" type="bgmix" depart="859.50">
        <route edges="NN_e_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2"/>
    </vehicle>
    <vehicle id="bg574" type="bgmix" depart="861.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0"/>
    </vehicle>
    <vehicle id="bg575" type="bgmix" depart="862.50">
        <route edges="mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3"/>
    </vehicle>
    <vehicle id="bg576" type="bgmix" depart="864.00">
        <route edges="mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg577" type="bgmix" depart="865.50">
        <route edges="mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg578" type="bgmix" depart="867.00">
        <route edges="mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 S2_SS2 SS2_SS1 SS1_S1 S1_N1"/>
    </vehicle>
    <vehicle id="bg579" type="bgmix" depart="868.50">
        <route edges="mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1"/>
    </vehicle>
    <vehicle id="bg580" type="bgmix" depart="870.00">
        <route edges="mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg581" type="bgmix" depart="871.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 ramp_E_on1"/>
    </vehicle>
    <vehicle id="bg582" type="bgmix" depart="873.00">
        <route edges="mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg583" type="bgmix" depart="874.50">
        <route edges="mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg584" type="bgmix" depart="876.00">
        <route edges="mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg585" type="bgmix" depart="877.50">
        <route edges="mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg586" type="bgmix" depart="879.00">
        <route edges="mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg587" type="bgmix" depart="880.50">
        <route edges="ramp_W_off3 N3_S3 ramp_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg588" type="bgmix" depart="882.00">
        <route edges="mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg589" type="bgmix" depart="883.50">
        <route edges="mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg590" type="bgmix" depart="885.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg591" type="bgmix" depart="886.50">
        <route edges="mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2"/>
    </vehicle>
    <vehicle id="bg592" type="bgmix" depart="888.00">
        <route edges="mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_NN2"/>
    </vehicle>
    <vehicle id="bg593" type="bgmix" depart="889.50">
        <route edges="mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN_w"/>
    </vehicle>
    <vehicle id="bg594" type="bgmix" depart="891.00">
        <route edges="mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0"/>
    </vehicle>
    <vehicle id="bg595" type="bgmix" depart="892.50">
        <route edges="N2_NN2 NN2_NN1 NN1_N1 N1_S1 S1_SS1"/>
    </vehicle>
    <vehicle id="bg596" type="bgmix" depart="894.00">
        <route edges="mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg597" type="bgmix" depart="895.50">
        <route edges="mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg598" type="bgmix" depart="897.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge ramp_W_off3 N3_NN3 NN3_NN_e"/>
    </vehicle>
    <vehicle id="bg599" type="bgmix" depart="898.50">
        <route edges="SS_e_SS3 SS3_S3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2"/>
    </vehicle>
    <vehicle id="bg600" type="bgmix" depart="900.00">
        <route edges="mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg601" type="bgmix" depart="901.50">
        <route edges="mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg602" type="bgmix" depart="903.00">
        <route edges="SS1_SS2 SS2_S2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg603" type="bgmix" depart="904.50">
        <route edges="SS2_S2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN1"/>
    </vehicle>
    <vehicle id="bg604" type="bgmix" depart="906.00">
        <route edges="mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 S0_SS0 SS0_SS_w"/>
    </vehicle>
    <vehicle id="bg605" type="bgmix" depart="907.50">
        <route edges="ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3"/>
    </vehicle>
    <vehicle id="bg606" type="bgmix" depart="909.00">
        <route edges="ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg607" type="bgmix" depart="910.50">
        <route edges="SS3_SS2 SS2_S2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg608" type="bgmix" depart="912.00">
        <route edges="NN1_NN2 NN2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1"/>
    </vehicle>
    <vehicle id="bg609" type="bgmix" depart="913.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 S0_SS0 SS0_SS_w"/>
    </vehicle>
    <vehicle id="bg610" type="bgmix" depart="915.00">
        <route edges="ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg611" type="bgmix" depart="916.50">
        <route edges="mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg612" type="bgmix" depart="918.00">
        <route edges="N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg613" type="bgmix" depart="919.50">
        <route edges="mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg614" type="bgmix" depart="921.00">
        <route edges="SS_w_SS0 SS0_SS1 SS1_SS2"/>
    </vehicle>
    <vehicle id="bg615" type="bgmix" depart="922.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg616" type="bgmix" depart="924.00">
        <route edges="mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1"/>
    </vehicle>
    <vehicle id="bg617" type="bgmix" depart="925.50">
        <route edges="mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg618" type="bgmix" depart="927.00">
        <route edges="mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 S0_SS0"/>
    </vehicle>
    <vehicle id="bg619" type="bgmix" depart="928.50">
        <route edges="mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg620" type="bgmix" depart="930.00">
        <route edges="mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg621" type="bgmix" depart="931.50">
        <route edges="mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg622" type="bgmix" depart="933.00">
        <route edges="S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 S0_SS0 SS0_SS_w SS_w_SS0 SS0_S0 S0_N0"/>
    </vehicle>
    <vehicle id="bg623" type="bgmix" depart="934.50">
        <route edges="S3_SS3 SS3_SS_e SS_e_SS3 SS3_S3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2"/>
    </vehicle>
    <vehicle id="bg624" type="bgmix" depart="936.00">
        <route edges="mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_SS3 SS3_SS2 SS2_S2 S2_N2"/>
    </vehicle>
    <vehicle id="bg625" type="bgmix" depart="937.50">
        <route edges="mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1"/>
    </vehicle>
    <vehicle id="bg626" type="bgmix" depart="939.00">
        <route edges="mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg627" type="bgmix" depart="940.50">
        <route edges="S1_SS1 SS1_SS2 SS2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3"/>
    </vehicle>
    <vehicle id="bg628" type="bgmix" depart="942.00">
        <route edges="mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg629" type="bgmix" depart="943.50">
        <route edges="N3_NN3 NN3_NN_e NN_e_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_NN2"/>
    </vehicle>
    <vehicle id="bg630" type="bgmix" depart="945.00">
        <route edges="mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1"/>
    </vehicle>
    <vehicle id="bg631" type="bgmix" depart="946.50">
        <route edges="mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 N3_NN3 NN3_NN_e"/>
    </vehicle>
    <vehicle id="bg632" type="bgmix" depart="948.00">
        <route edges="ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg633" type="bgmix" depart="949.50">
        <route edges="N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg634" type="bgmix" depart="951.00">
        <route edges="mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg635" type="bgmix" depart="952.50">
        <route edges="mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0"/>
    </vehicle>
    <vehicle id="bg636" type="bgmix" depart="954.00">
        <route edges="mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_NN2 NN2_NN3"/>
    </vehicle>
    <vehicle id="bg637" type="bgmix" depart="955.50">
        <route edges="mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg638" type="bgmix" depart="957.00">
        <route edges="mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1"/>
    </vehicle>
    <vehicle id="bg639" type="bgmix" depart="958.50">
        <route edges="ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_SS3"/>
    </vehicle>
    <vehicle id="bg640" type="bgmix" depart="960.00">
        <route edges="mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1"/>
    </vehicle>
    <vehicle id="bg641" type="bgmix" depart="961.50">
        <route edges="mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1"/>
    </vehicle>
    <vehicle id="bg642" type="bgmix" depart="963.00">
        <route edges="mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 N2_NN2"/>
    </vehicle>
    <vehicle id="bg643" type="bgmix" depart="964.50">
        <route edges="ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg644" type="bgmix" depart="966.00">
        <route edges="mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 N3_NN3 NN3_NN_e"/>
    </vehicle>
    <vehicle id="bg645" type="bgmix" depart="967.50">
        <route edges="SS_w_SS0 SS0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 N2_NN2 NN2_NN3"/>
    </vehicle>
    <vehicle id="bg646" type="bgmix" depart="969.00">
        <route edges="mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1"/>
    </vehicle>
    <vehicle id="bg647" type="bgmix" depart="970.50">
        <route edges="mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 S0_SS0 SS0_SS_w"/>
    </vehicle>
    <vehicle id="bg648" type="bgmix" depart="972.00">
        <route edges="ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1"/>
    </vehicle>
    <vehicle id="bg649" type="bgmix" depart="973.50">
        <route edges="mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg650" type="bgmix" depart="975.00">
        <route edges="NN_e_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN_w"/>
    </vehicle>
    <vehicle id="bg651" type="bgmix" depart="976.50">
        <route edges="ramp_W_off3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1"/>
    </vehicle>
    <vehicle id="bg652" type="bgmix" depart="978.00">
        <route edges="mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg653" type="bgmix" depart="979.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3"/>
    </vehicle>
    <vehicle id="bg654" type="bgmix" depart="981.00">
        <route edges="S1_SS1 SS1_SS2 SS2_S2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg655" type="bgmix" depart="982.50">
        <route edges="mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 N3_NN3 NN3_NN2"/>
    </vehicle>
    <vehicle id="bg656" type="bgmix" depart="984.00">
        <route edges="NN3_NN2 NN2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg657" type="bgmix" depart="985.50">
        <route edges="ramp_W_on3"/>
    </vehicle>
    <vehicle id="bg658" type="bgmix" depart="987.00">
        <route edges="NN3_NN2 NN2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2"/>
    </vehicle>
    <vehicle id="bg659" type="bgmix" depart="988.50">
        <route edges="ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_SS3 SS3_SS_e"/>
    </vehicle>
    <vehicle id="bg660" type="bgmix" depart="990.00">
        <route edges="mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_SS3 SS3_SS2"/>
    </vehicle>
    <vehicle id="bg661" type="bgmix" depart="991.50">
        <route edges="mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 N3_NN3"/>
    </vehicle>
    <vehicle id="bg662" type="bgmix" depart="993.00">
        <route edges="ramp_E_off1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3"/>
    </vehicle>
    <vehicle id="bg663" type="bgmix" depart="994.50">
        <route edges="mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0"/>
    </vehicle>
    <vehicle id="bg664" type="bgmix" depart="996.00">
        <route edges="S1_SS1 SS1_SS0 SS0_S0 S0_N0"/>
    </vehicle>
    <vehicle id="bg665" type="bgmix" depart="997.50">
        <route edges="SS_e_SS3 SS3_S3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0"/>
    </vehicle>
    <vehicle id="bg666" type="bgmix" depart="999.00">
        <route edges="mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg667" type="bgmix" depart="1000.50">
        <route edges="mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg668" type="bgmix" depart="1002.00">
        <route edges="ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg669" type="bgmix" depart="1003.50">
        <route edges="ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg670" type="bgmix" depart="1005.00">
        <route edges="NN0_NN1 NN1_N1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg671" type="bgmix" depart="1006.50">
        <route edges="ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2"/>
    </vehicle>
    <vehicle id="bg672" type="bgmix" depart="1008.00">
        <route edges="SS3_SS2 SS2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg673" type="bgmix" depart="1009.50">
        <route edges="NN_w_NN0 NN0_N0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg674" type="bgmix" depart="1011.00">
        <route edges="mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3"/>
    </vehicle>
    <vehicle id="bg675" type="bgmix" depart="1012.50">
        <route edges="NN_e_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 S2_SS2 SS2_SS1"/>
    </vehicle>
    <vehicle id="bg676" type="bgmix" depart="1014.00">
        <route edges="mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg677" type="bgmix" depart="1015.50">
        <route edges="mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 S0_SS0 SS0_SS_w"/>
    </vehicle>
    <vehicle id="bg678" type="bgmix" depart="1017.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2"/>
    </vehicle>
    <vehicle id="bg679" type="bgmix" depart="1018.50">
        <route edges="ramp_W_off1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg680" type="bgmix" depart="1020.00">
        <route edges="mw_W_off3_W_on3"/>
    </vehicle>
    <vehicle id="bg681" type="bgmix" depart="1021.50">
        <route edges="ramp_W_off1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg682" type="bgmix" depart="1023.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge ramp_E_off0 S0_N0 ramp_W_on0 mw_W_on0_W_end-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg683" type="bgmix" depart="1024.50">
        <route edges="NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg684" type="bgmix" depart="1026.00">
        <route edges="N3_S3 S3_SS3 SS3_SS2 SS2_S2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2"/>
    </vehicle>
    <vehicle id="bg685" type="bgmix" depart="1027.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2"/>
    </vehicle>
    <vehicle id="bg686" type="bgmix" depart="1029.00">
        <route edges="NN_w_NN0 NN0_N0 ramp_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg687" type="bgmix" depart="1030.50">
        <route edges="mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 S0_SS0 SS0_SS_w"/>
    </vehicle>
    <vehicle id="bg688" type="bgmix" depart="1032.00">
        <route edges="ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN_w"/>
    </vehicle>
    <vehicle id="bg689" type="bgmix" depart="1033.50">
        <route edges="mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg690" type="bgmix" depart="1035.00">
        <route edges="ramp_E_off1 S1_N1 N1_NN1 NN1_NN2"/>
    </vehicle>
    <vehicle id="bg691" type="bgmix" depart="1036.50">
        <route edges="SS_w_SS0 SS0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg692" type="bgmix" depart="1038.00">
        <route edges="NN_e_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 S0_SS0"/>
    </vehicle>
    <vehicle id="bg693" type="bgmix" depart="1039.50">
        <route edges="NN_e_NN3 NN3_N3 N3_S3 ramp_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg694" type="bgmix" depart="1041.00">
        <route edges="mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 S1_SS1 SS1_SS2"/>
    </vehicle>
    <vehicle id="bg695" type="bgmix" depart="1042.50">
        <route edges="SS_w_SS0 SS0_S0 S0_N0 N0_NN0 NN0_NN_w NN_w_NN0 NN0_N0"/>
    </vehicle>
    <vehicle id="bg696" type="bgmix" depart="1044.00">
        <route edges="mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg697" type="bgmix" depart="1045.50">
        <route edges="mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3"/>
    </vehicle>
    <vehicle id="bg698" type="bgmix" depart="1047.00">
        <route edges="mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg699" type="bgmix" depart="1048.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg700" type="bgmix" depart="1050.00">
        <route edges="ramp_W_off3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN_w"/>
    </vehicle>
    <vehicle id="bg701" type="bgmix" depart="1051.50">
        <route edges="mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_NN2 NN2_NN1"/>
    </vehicle>
    <vehicle id="bg702" type="bgmix" depart="1053.00">
        <route edges="mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_SS3 SS3_SS_e"/>
    </vehicle>
    <vehicle id="bg703" type="bgmix" depart="1054.50">
        <route edges="mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1"/>
    </vehicle>
    <vehicle id="bg704" type="bgmix" depart="1056.00">
        <route edges="S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1"/>
    </vehicle>
    <vehicle id="bg705" type="bgmix" depart="1057.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 N1_NN1"/>
    </vehicle>
    <vehicle id="bg706" type="bgmix" depart="1059.00">
        <route edges="mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg707" type="bgmix" depart="1060.50">
        <route edges="mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 N1_NN1 NN1_NN0 NN0_N0"/>
    </vehicle>
    <vehicle id="bg708" type="bgmix" depart="1062.00">
        <route edges="mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg709" type="bgmix" depart="1063.50">
        <route edges="mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN_w"/>
    </vehicle>
    <vehicle id="bg710" type="bgmix" depart="1065.00">
        <route edges="mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_SS1 SS1_SS0"/>
    </vehicle>
    <vehicle id="bg711" type="bgmix" depart="1066.50">
        <route edges="mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN_w"/>
    </vehicle>
    <vehicle id="bg712" type="bgmix" depart="1068.00">
        <route edges="NN_e_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3"/>
    </vehicle>
    <vehicle id="bg713" type="bgmix" depart="1069.50">
        <route edges="mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg714" type="bgmix" depart="1071.00">
        <route edges="mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_SS2 SS2_SS3 SS3_S3"/>
    </vehicle>
    <vehicle id="bg715" type="bgmix" depart="1072.50">
        <route edges="mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 N3_NN3 NN3_NN_e"/>
    </vehicle>
    <vehicle id="bg716" type="bgmix" depart="1074.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge ramp_E_off0 S0_N0 N0_NN0 NN0_NN_w"/>
    </vehicle>
    <vehicle id="bg717" type="bgmix" depart="1075.50">
        <route edges="mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1"/>
    </vehicle>
    <vehicle id="bg718" type="bgmix" depart="1077.00">
        <route edges="SS_e_SS3 SS3_S3 ramp_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg719" type="bgmix" depart="1078.50">
        <route edges="mw_E_start_E_off0-AddedOffRampEdge ramp_E_off0 S0_N0 ramp_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg720" type="bgmix" depart="1080.00">
        <route edges="mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 S2_SS2 SS2_SS3"/>
    </vehicle>
    <vehicle id="bg721" type="bgmix" depart="1081.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 S2_SS2 SS2_SS1 SS1_S1 S1_N1"/>
    </vehicle>
    <vehicle id="bg722" type="bgmix" depart="1083.00">
        <route edges="ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0"/>
    </vehicle>
    <vehicle id="bg723" type="bgmix" depart="1084.50">
        <route edges="mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3"/>
    </vehicle>
    <vehicle id="bg724" type="bgmix" depart="1086.00">
        <route edges="ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0"/>
    </vehicle>
    <vehicle id="bg725" type="bgmix" depart="1087.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_SS3 SS3_SS2"/>
    </vehicle>
    <vehicle id="bg726" type="bgmix" depart="1089.00">
        <route edges="NN_w_NN0 NN0_N0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1"/>
    </vehicle>
    <vehicle id="bg727" type="bgmix" depart="1090.50">
        <route edges="S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2"/>
    </vehicle>
    <vehicle id="bg728" type="bgmix" depart="1092.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 S0_SS0 SS0_SS1"/>
    </vehicle>
    <vehicle id="bg729" type="bgmix" depart="1093.50">
        <route edges="ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg730" type="bgmix" depart="1095.00">
        <route edges="mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0"/>
    </vehicle>
    <vehicle id="bg731" type="bgmix" depart="1096.50">
        <route edges="mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_NN2 NN2_NN1"/>
    </vehicle>
    <vehicle id="bg732" type="bgmix" depart="1098.00">
        <route edges="mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_SS1 SS1_SS2"/>
    </vehicle>
    <vehicle id="bg733" type="bgmix" depart="1099.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2"/>
    </vehicle>
    <vehicle id="bg734" type="bgmix" depart="1101.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg735" type="bgmix" depart="1102.50">
        <route edges="mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0"/>
    </vehicle>
    <vehicle id="bg736" type="bgmix" depart="1104.00">
        <route edges="mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 S1_SS1 SS1_SS0 SS0_S0"/>
    </vehicle>
    <vehicle id="bg737" type="bgmix" depart="1105.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg738" type="bgmix" depart="1107.00">
        <route edges="S3_SS3 SS3_SS2 SS2_S2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN1"/>
    </vehicle>
    <vehicle id="bg739" type="bgmix" depart="1108.50">
        <route edges="mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg740" type="bgmix" depart="1110.00">
        <route edges="mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg741" type="bgmix" depart="1111.50">
        <route edges="S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg742" type="bgmix" depart="1113.00">
        <route edges="ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2"/>
    </vehicle>
    <vehicle id="bg743" type="bgmix" depart="1114.50">
        <route edges="mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN_w"/>
    </vehicle>
    <vehicle id="bg744" type="bgmix" depart="1116.00">
        <route edges="mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2"/>
    </vehicle>
    <vehicle id="bg745" type="bgmix" depart="1117.50">
        <route edges="S1_SS1 SS1_SS2 SS2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2"/>
    </vehicle>
    <vehicle id="bg746" type="bgmix" depart="1119.00">
        <route edges="SS_w_SS0 SS0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1"/>
    </vehicle>
    <vehicle id="bg747" type="bgmix" depart="1120.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 S2_SS2 SS2_SS1"/>
    </vehicle>
    <vehicle id="bg748" type="bgmix" depart="1122.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg749" type="bgmix" depart="1123.50">
        <route edges="mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3"/>
    </vehicle>
    <vehicle id="bg750" type="bgmix" depart="1125.00">
        <route edges="NN_w_NN0 NN0_N0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 N2_NN2 NN2_NN3 NN3_N3 N3_S3"/>
    </vehicle>
    <vehicle id="bg751" type="bgmix" depart="1126.50">
        <route edges="mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2"/>
    </vehicle>
    <vehicle id="bg752" type="bgmix" depart="1128.00">
        <route edges="mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN_w"/>
    </vehicle>
    <vehicle id="bg753" type="bgmix" depart="1129.50">
        <route edges="mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3"/>
    </vehicle>
    <vehicle id="bg754" type="bgmix" depart="1131.00">
        <route edges="mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg755" type="bgmix" depart="1132.50">
        <route edges="mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1"/>
    </vehicle>
    <vehicle id="bg756" type="bgmix" depart="1134.00">
        <route edges="SS2_SS3 SS3_S3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg757" type="bgmix" depart="1135.50">
        <route edges="SS_w_SS0 SS0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg758" type="bgmix" depart="1137.00">
        <route edges="SS3_SS2 SS2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg759" type="bgmix" depart="1138.50">
        <route edges="mw_E_on0_E_off1-AddedOffRampEdge ramp_E_off1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge mw_W_on0_W_end"/>
    </vehicle>
    <vehicle id="bg760" type="bgmix" depart="1140.00">
        <route edges="mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg761" type="bgmix" depart="1141.50">
        <route edges="mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge mw_W_off0_W_on0 mw_W_on0_W_end-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg762" type="bgmix" depart="1143.00">
        <route edges="mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2"/>
    </vehicle>
    <vehicle id="bg763" type="bgmix" depart="1144.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2"/>
    </vehicle>
    <vehicle id="bg764" type="bgmix" depart="1146.00">
        <route edges="NN2_NN1 NN1_N1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 N3_NN3 NN3_NN_e"/>
    </vehicle>
    <vehicle id="bg765" type="bgmix" depart="1147.50">
        <route edges="NN_e_NN3 NN3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2"/>
    </vehicle>
    <vehicle id="bg766" type="bgmix" depart="1149.00">
        <route edges="mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg767" type="bgmix" depart="1150.50">
        <route edges="S2_N2 N2_NN2 NN2_NN3 NN3_N3 N3_S3 S3_SS3"/>
    </vehicle>
    <vehicle id="bg768" type="bgmix" depart="1152.00">
        <route edges="NN0_N0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2"/>
    </vehicle>
    <vehicle id="bg769" type="bgmix" depart="1153.50">
        <route edges="mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1"/>
    </vehicle>
    <vehicle id="bg770" type="bgmix" depart="1155.00">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg771" type="bgmix" depart="1156.50">
        <route edges="mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2"/>
    </vehicle>
    <vehicle id="bg772" type="bgmix" depart="1158.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3"/>
    </vehicle>
    <vehicle id="bg773" type="bgmix" depart="1159.50">
        <route edges="mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_NN0 NN0_NN1"/>
    </vehicle>
    <vehicle id="bg774" type="bgmix" depart="1161.00">
        <route edges="mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg775" type="bgmix" depart="1162.50">
        <route edges="mw_W_start_W_off3 mw_W_start_W_off3-AddedOffRampEdge mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2"/>
    </vehicle>
    <vehicle id="bg776" type="bgmix" depart="1164.00">
        <route edges="ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg777" type="bgmix" depart="1165.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge mw_E_off0_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2"/>
    </vehicle>
    <vehicle id="bg778" type="bgmix" depart="1167.00">
        <route edges="mw_W_off3_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg779" type="bgmix" depart="1168.50">
        <route edges="mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2"/>
    </vehicle>
    <vehicle id="bg780" type="bgmix" depart="1170.00">
        <route edges="SS_w_SS0 SS0_S0 S0_N0 ramp_W_on0"/>
    </vehicle>
    <vehicle id="bg781" type="bgmix" depart="1171.50">
        <route edges="mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge"/>
    </vehicle>
    <vehicle id="bg782" type="bgmix" depart="1173.00">
        <route edges="mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2 N2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge mw_E_off3_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
    <vehicle id="bg783" type="bgmix" depart="1174.50">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge ramp_E_off0 S0_N0 N0_NN0 NN0_NN_w"/>
    </vehicle>
    <vehicle id="bg784" type="bgmix" depart="1176.00">
        <route edges="N1_NN1 NN1_NN0 NN0_N0 N0_S0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1"/>
    </vehicle>
    <vehicle id="bg785" type="bgmix" depart="1177.50">
        <route edges="SS_e_SS3 SS3_S3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge mw_W_off2_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg786" type="bgmix" depart="1179.00">
        <route edges="mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 ramp_W_on0"/>
    </vehicle>
    <vehicle id="bg787" type="bgmix" depart="1180.50">
        <route edges="SS3_SS2 SS2_S2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 S1_SS1 SS1_SS2"/>
    </vehicle>
    <vehicle id="bg788" type="bgmix" depart="1182.00">
        <route edges="ramp_E_off0 ramp_E_on0 mw_E_on0_E_off1-AddedOnRampEdge mw_E_on0_E_off1 mw_E_on0_E_off1-AddedOffRampEdge mw_E_off1_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge ramp_E_off2 S2_N2 N2_NN2 NN2_NN3"/>
    </vehicle>
    <vehicle id="bg789" type="bgmix" depart="1183.50">
        <route edges="mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2"/>
    </vehicle>
    <vehicle id="bg790" type="bgmix" depart="1185.00">
        <route edges="mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge ramp_W_off1 N1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_N3 ramp_W_on3 mw_W_on3_W_off2-AddedOnRampEdge mw_W_on3_W_off2 mw_W_on3_W_off2-AddedOffRampEdge ramp_W_off2"/>
    </vehicle>
    <vehicle id="bg791" type="bgmix" depart="1186.50">
        <route edges="N2_S2 S2_SS2 SS2_SS1 SS1_S1 S1_N1 ramp_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge ramp_W_off0 N0_S0"/>
    </vehicle>
    <vehicle id="bg792" type="bgmix" depart="1188.00">
        <route edges="mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg793" type="bgmix" depart="1189.50">
        <route edges="N3_S3 S3_SS3 SS3_SS2 SS2_S2 S2_N2 ramp_W_on2 mw_W_on2_W_off1-AddedOnRampEdge mw_W_on2_W_off1 mw_W_on2_W_off1-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg794" type="bgmix" depart="1191.00">
        <route edges="SS3_SS2 SS2_S2 ramp_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3"/>
    </vehicle>
    <vehicle id="bg795" type="bgmix" depart="1192.50">
        <route edges="mw_W_on2_W_off1-AddedOffRampEdge mw_W_off1_W_on1 mw_W_on1_W_off0-AddedOnRampEdge mw_W_on1_W_off0 mw_W_on1_W_off0-AddedOffRampEdge"/>
    </vehicle>
    <vehicle id="bg796" type="bgmix" depart="1194.00">
        <route edges="mw_E_start_E_off0 mw_E_start_E_off0-AddedOffRampEdge ramp_E_off0 S0_SS0 SS0_SS_w"/>
    </vehicle>
    <vehicle id="bg797" type="bgmix" depart="1195.50">
        <route edges="mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_SS3"/>
    </vehicle>
    <vehicle id="bg798" type="bgmix" depart="1197.00">
        <route edges="SS0_SS1 SS1_S1 ramp_E_on1 mw_E_on1_E_off2-AddedOnRampEdge mw_E_on1_E_off2 mw_E_on1_E_off2-AddedOffRampEdge mw_E_off2_E_on2 mw_E_on2_E_off3-AddedOnRampEdge mw_E_on2_E_off3 mw_E_on2_E_off3-AddedOffRampEdge ramp_E_off3 S3_SS3"/>
    </vehicle>
    <vehicle id="bg799" type="bgmix" depart="1198.50">
        <route edges="N3_S3 ramp_E_on3 mw_E_on3_E_end-AddedOnRampEdge mw_E_on3_E_end"/>
    </vehicle>
</routes>
