<?xml version="1.0" encoding="UTF-8" ?>
<!--
  OPT-IN LAN profile: a team spread across machines. Discovery is SIMPLE multicast
  (239.255.0.1) on every interface and user data goes over UDPv4 between hosts (plus shared
  memory between processes of one host). Only use it on a network you are allowed to multicast
  on; the test suite uses it only inside network namespaces it creates itself.
  Select it with --qos launch/qos/lan.xml.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>fais_lan_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>fais_shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="fais_participant">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>fais_shm</transport_id>
          <transport_id>fais_lan_udp</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>4</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
