<?xml version="1.0" encoding="UTF-8" ?>
<!--
  FAIS default participant profile: loopback only. Nothing any FAIS process sends may leave the
  machine (README "Network safety"), so:
  - the built-in transports are off (they would multicast discovery out of every interface);
  - user data goes over shared memory, or UDPv4 restricted to 127.0.0.1 by the whitelist;
  - discovery is unicast: participants announce themselves to 127.0.0.1 on the ports of the
    first `maxInitialPeersRange` participant ids of the domain, and listen on 127.0.0.1 only.
    No multicast locator is announced or used.
  Loaded explicitly by fais::transport::Participant (never as a default profile file).
  Verify after a change: strace -f -e trace=sendto,sendmsg shows only 127.0.0.1 destinations.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>fais_loopback_udp</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <!-- A full team is ~100 participants (kernel, gis, simulators, up to ~100 agents, tools);
             a participant announces itself to the ports of ids 0..range-1. 120 is the most that
             stays inside the domain's 250 ports (7400 + 250 d + 10 + 2 id + 1), so a run never
             announces itself into the next domain's ports. FAIS's own processes narrow it
             (fais::transport::Seat): agents to the gis's and the kernel's ids, those to ids 0-7. -->
        <maxInitialPeersRange>120</maxInitialPeersRange>
        <!-- 60 processes announcing at once overflow the 208 kB default (kobe, 60 agents: 1.1
             million receive-buffer drops in one run, each a repair later); 4 MB is
             net.core.rmem_max on Debian 12, larger asks are cut to it. -->
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>fais_shm</transport_id>
        <type>SHM</type>
        <!-- Fast DDS 2.9 sends a heartbeat to every matched reader each time a writer has sent
             "the smallest send buffer of its transports" since the last one (StatefulWriter::
             send_heartbeat_piggyback_nts_, counting a flow controller's bytes cumulatively), and
             the default 512 kB segment was that smallest buffer. The kernel's discovery writer
             bringing 60 late agents up to date so sent ~700 heartbeats to all of them, each
             answered: 40 000-90 000 datagrams before cycle 1. 4 MB, as the UDP buffers above:
             kobe with 60, 25 000-59 000 datagrams, cycle 1 after 1.9-2.6 s instead of 2.1-3.4 s
             (issue 11). Segment pages are touched only as used. -->
        <segment_size>4194304</segment_size>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="fais_participant">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>fais_shm</transport_id>
          <transport_id>fais_loopback_udp</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <!-- A vanished process (crash, kill -9) is noticed within 4 s (issue 3: agents whose
                 participant is gone are not waited for). -->
            <leaseDuration><sec>4</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
