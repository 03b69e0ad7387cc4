<?xml version="1.0" encoding="UTF-8" ?>
<!-- QoS of the distributed igmpc runtime (Fast DDS 2.9). docs/runtime.md explains each choice.
     Loaded explicitly (option qos FILE), through FASTRTPS_DEFAULT_PROFILES_FILE, or, with neither, from
     the copy built into every binary. Every data_writer and data_reader profile is named after
     its topic; the runtime refuses to start if one is missing. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>igmpc_udpv4</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
      <!-- The default 512 KB segment overflows when a reader's backlog grows (a late joiner
           replaying transient-local history): "Buffer is being invalidated". -->
      <transport_descriptor>
        <transport_id>igmpc_shm</transport_id>
        <type>SHM</type>
        <segment_size>4194304</segment_size>
      </transport_descriptor>
    </transport_descriptors>

    <!-- Default: shared memory between processes of one host, UDPv4 otherwise (the built-in pair,
         with a larger segment). A crashed peer is forgotten after the 10 s lease. -->
    <participant profile_name="igmpc_participant">
      <rtps>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>10</sec><nanosec>0</nanosec></leaseDuration>
            <leaseAnnouncement><sec>2</sec><nanosec>0</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
        <userTransports>
          <transport_id>igmpc_shm</transport_id>
          <transport_id>igmpc_udpv4</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <!-- UDPv4 only: processes in different network namespaces or hosts. Without it two
         namespaces of one host would still talk through /dev/shm, not the network. -->
    <participant profile_name="igmpc_participant_udp">
      <rtps>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>10</sec><nanosec>0</nanosec></leaseDuration>
            <leaseAnnouncement><sec>2</sec><nanosec>0</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
        <userTransports>
          <transport_id>igmpc_udpv4</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <!-- Every writer and reader below turns data sharing OFF. Fast DDS would otherwise share
         bounded samples through /dev/shm between processes of one host whatever the transport:
         across network namespaces too (bypassing the network a test cuts or drops packets on),
         and a killed process's data-sharing segments are never removed (`fastdds shm clean`
         does not know them). Traffic then takes exactly the transport the participant profile
         names. -->
    <!-- The simulator's clock: only the latest step matters; a late joiner gets it at once. -->
    <data_writer profile_name="igmpc/step_clock">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>1</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <!-- Lost UDP samples are repaired at the next heartbeat: 3 s by default, too slow for a
             lockstep loop. -->
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="igmpc/step_clock">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>1</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- GPS pose per robot (key) and step: every step is needed by the coordinator and the agent. -->
    <data_writer profile_name="igmpc/geolocation/uav_pose">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>16384</max_samples>
          <max_instances>256</max_instances>
          <max_samples_per_instance>64</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <!-- Lost UDP samples are repaired at the next heartbeat: 3 s by default, too slow for a
             lockstep loop. -->
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="igmpc/geolocation/uav_pose">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>16384</max_samples>
          <max_instances>256</max_instances>
          <max_samples_per_instance>64</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- Each UAV's measurements per step; none may be lost in lockstep. -->
    <data_writer profile_name="igmpc/geolocation/camera_observations">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>16384</max_samples>
          <max_instances>256</max_instances>
          <max_samples_per_instance>64</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <!-- Lost UDP samples are repaired at the next heartbeat: 3 s by default, too slow for a
             lockstep loop. -->
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="igmpc/geolocation/camera_observations">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>16384</max_samples>
          <max_instances>256</max_instances>
          <max_samples_per_instance>64</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- Fused exactly once: nothing may be overwritten; a restarted coordinator replays them all.
         Bounded at 32768 per agent (one instance): a larger bound costs startup time, since Fast
         DDS reserves the instance's history up front (200000: 0.7 s per writer). -->
    <data_writer profile_name="igmpc/geolocation/contribution">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>32768</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>32768</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <!-- Lost UDP samples are repaired at the next heartbeat: 3 s by default, too slow for a
             lockstep loop. -->
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="igmpc/geolocation/contribution">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>32768</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>32768</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- As contributions: a detection initialises a target, it must not be lost. A robot detects
         each target only until the coordinator has fused it, so 4096 is ample. -->
    <data_writer profile_name="igmpc/geolocation/detection">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>4096</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>4096</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <!-- Lost UDP samples are repaired at the next heartbeat: 3 s by default, too slow for a
             lockstep loop. -->
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="igmpc/geolocation/detection">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>4096</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>4096</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- Says which sequence numbers make a robot's step complete; all are kept (4096 steps per
         robot). -->
    <data_writer profile_name="igmpc/geolocation/step_report">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>1048576</max_samples>
          <max_instances>256</max_instances>
          <max_samples_per_instance>4096</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <!-- Lost UDP samples are repaired at the next heartbeat: 3 s by default, too slow for a
             lockstep loop. -->
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="igmpc/geolocation/step_report">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>1048576</max_samples>
          <max_instances>256</max_instances>
          <max_samples_per_instance>4096</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- A restarted agent needs only the latest fused belief. -->
    <data_writer profile_name="igmpc/geolocation/fused_estimate">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>4</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>4</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <!-- Lost UDP samples are repaired at the next heartbeat: 3 s by default, too slow for a
             lockstep loop. -->
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="igmpc/geolocation/fused_estimate">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>4</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>4</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- Only the newest plan of each robot (key) is acted on. -->
    <data_writer profile_name="igmpc/geolocation/plan">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>1024</max_samples>
          <max_instances>256</max_instances>
          <max_samples_per_instance>4</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <!-- Lost UDP samples are repaired at the next heartbeat: 3 s by default, too slow for a
             lockstep loop. -->
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="igmpc/geolocation/plan">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>1024</max_samples>
          <max_instances>256</max_instances>
          <max_samples_per_instance>4</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- The simulator acts on each robot's (key) command of the current step. -->
    <data_writer profile_name="igmpc/geolocation/command">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>1024</max_samples>
          <max_instances>256</max_instances>
          <max_samples_per_instance>4</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <!-- Lost UDP samples are repaired at the next heartbeat: 3 s by default, too slow for a
             lockstep loop. -->
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="igmpc/geolocation/command">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>1024</max_samples>
          <max_instances>256</max_instances>
          <max_samples_per_instance>4</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- Periodic liveness: a lost heartbeat is replaced by the next one. -->
    <data_writer profile_name="igmpc/heartbeat">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>256</max_samples>
          <max_instances>256</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>BEST_EFFORT</kind>
        </reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_writer>
    <data_reader profile_name="igmpc/heartbeat">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>256</max_samples>
          <max_instances>256</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>BEST_EFFORT</kind>
        </reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <!-- SPLAM ground truth per step, for the run record only. -->
    <data_writer profile_name="igmpc/splam/pose_truth">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>16384</max_samples>
          <max_instances>256</max_instances>
          <max_samples_per_instance>64</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <!-- Lost UDP samples are repaired at the next heartbeat: 3 s by default, too slow for a
             lockstep loop. -->
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="igmpc/splam/pose_truth">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>16384</max_samples>
          <max_instances>256</max_instances>
          <max_samples_per_instance>64</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- The SPLAM robot's measurements per step; none may be lost in lockstep. -->
    <data_writer profile_name="igmpc/splam/range_bearing_observations">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>16384</max_samples>
          <max_instances>256</max_instances>
          <max_samples_per_instance>64</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <!-- Lost UDP samples are repaired at the next heartbeat: 3 s by default, too slow for a
             lockstep loop. -->
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="igmpc/splam/range_bearing_observations">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>16384</max_samples>
          <max_instances>256</max_instances>
          <max_samples_per_instance>64</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- The SPLAM robot's control of the current step. -->
    <data_writer profile_name="igmpc/splam/command">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>1024</max_samples>
          <max_instances>256</max_instances>
          <max_samples_per_instance>4</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <!-- Lost UDP samples are repaired at the next heartbeat: 3 s by default, too slow for a
             lockstep loop. -->
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="igmpc/splam/command">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>1024</max_samples>
          <max_instances>256</max_instances>
          <max_samples_per_instance>4</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>
  </profiles>
</dds>
