<launch>
  <!-- One run over several hosts under one master: a sim server on every host, a learner on each
       of the first two, and the evolver here. Every host needs the suite at the same path (the
       env-loader sources it there), ssh access without a password from this host (roslaunch starts
       remote nodes over ssh; the host key must be in known_hosts), and ROS_IP or ROS_HOSTNAME
       set to an address the others reach.

         roslaunch lamarck_evolution cluster.launch mode:=lamarckian seed:=1 \
             config:=$(rospack find lamarck_core)/config/paper.yaml bag:=$PWD/results/lam_1.bag \
             host_a:=node01 host_b:=node02 host_c:=node03 host_d:=node04 user:=$USER

       With the defaults (every host "localhost") it runs as four sim servers on this machine.
       For more hosts, copy a machine entry and its group. Learners share every sim server: each
       server takes pieces of work when it is free, so a slow host slows only its own share. -->
  <arg name="mode" default="lamarckian" doc="the system: lamarckian, darwinian, fixed_body_lamarckian or fixed_body_darwinian"/>
  <arg name="config" default="$(find lamarck_core)/config/paper.yaml" doc="the experiment file (relative: from the directory roslaunch was started in)"/>
  <arg name="seed" default="1" doc="the run's seed, an integer >= 0"/>
  <arg name="bag" default="$(env PWD)/results/$(arg mode)_$(arg seed).bag" doc="the run's bag; an existing one is resumed"/>
  <!-- A seed that is not a non-negative integer makes no namespace of its own (a name such as
       lamarckian_-3 is not a valid one, and every node would abort on it): the evolver, started
       in the namespace <mode>_invalid_seed, refuses it by name. -->
  <arg name="ns" default="$(eval mode + '_' + (str(seed) if str(seed).isdigit() else 'invalid_seed'))" doc="the run's namespace; by default MODE_SEED"/>
  <arg name="threads" default="0" doc="simulation threads of each host's sim server; 0: all of its cores"/>
  <!-- The sim servers restart when they fail (respawn), and log to files: one refusing its
       threads would restart again and again unseen. A value that is not an integer >= 0 stops
       roslaunch before it starts anything, with an error that quotes it. -->
  <arg name="checked_threads"
       value="$(eval int(threads) if str(threads).isdigit() else int('threads must be an integer &gt;= 0, not ' + str(threads)))"/>
  <arg name="max_in_flight" default="0" doc="Learn requests in flight at once; 0: a whole generation"/>
  <arg name="host_a" default="localhost" doc="host of the first sim server and learner"/>
  <arg name="host_b" default="localhost" doc="host of the second sim server and learner"/>
  <arg name="host_c" default="localhost" doc="host of the third sim server"/>
  <arg name="host_d" default="localhost" doc="host of the fourth sim server"/>
  <arg name="user" default="$(optenv USER root)" doc="the ssh user on every host"/>
  <arg name="env_loader" default="$(find lamarck_evolution)/scripts/env_loader.sh" doc="the script that sets up ROS on each host"/>

  <machine name="host_a" address="$(arg host_a)" user="$(arg user)" env-loader="$(arg env_loader)"/>
  <machine name="host_b" address="$(arg host_b)" user="$(arg user)" env-loader="$(arg env_loader)"/>
  <machine name="host_c" address="$(arg host_c)" user="$(arg user)" env-loader="$(arg env_loader)"/>
  <machine name="host_d" address="$(arg host_d)" user="$(arg user)" env-loader="$(arg env_loader)"/>

  <group ns="$(arg ns)">
    <!-- Sim servers and learners keep only deployment parameters; a crashed one is started again,
         and its work meanwhile goes to the others. -->
    <group ns="host_a">
      <node machine="host_a" pkg="lamarck_sim" type="sim_server" name="sim_server" respawn="true" respawn_delay="2">
        <param name="threads" value="$(arg checked_threads)"/>
      </node>
      <node machine="host_a" pkg="lamarck_learning" type="learner" name="learner" respawn="true" respawn_delay="2">
        <rosparam param="sim_servers" subst_value="true">[/$(arg ns)/host_a/evaluate, /$(arg ns)/host_b/evaluate, /$(arg ns)/host_c/evaluate, /$(arg ns)/host_d/evaluate]</rosparam>
      </node>
    </group>
    <group ns="host_b">
      <node machine="host_b" pkg="lamarck_sim" type="sim_server" name="sim_server" respawn="true" respawn_delay="2">
        <param name="threads" value="$(arg checked_threads)"/>
      </node>
      <node machine="host_b" pkg="lamarck_learning" type="learner" name="learner" respawn="true" respawn_delay="2">
        <rosparam param="sim_servers" subst_value="true">[/$(arg ns)/host_b/evaluate, /$(arg ns)/host_c/evaluate, /$(arg ns)/host_d/evaluate, /$(arg ns)/host_a/evaluate]</rosparam>
      </node>
    </group>
    <group ns="host_c">
      <node machine="host_c" pkg="lamarck_sim" type="sim_server" name="sim_server" respawn="true" respawn_delay="2">
        <param name="threads" value="$(arg checked_threads)"/>
      </node>
    </group>
    <group ns="host_d">
      <node machine="host_d" pkg="lamarck_sim" type="sim_server" name="sim_server" respawn="true" respawn_delay="2">
        <param name="threads" value="$(arg checked_threads)"/>
      </node>
    </group>
    <!-- The only reader of the experiment file: it sends the settings with every request. -->
    <!-- supervised_evolver: the evolver, started again to resume from its bag if it crashes;
         the launch ends when it ends (its run complete, or an error it would repeat). -->
    <node pkg="lamarck_evolution" type="supervised_evolver" name="evolver" output="screen" required="true">
      <param name="max_in_flight" value="$(arg max_in_flight)"/>
      <param name="config" value="$(arg config)"/>
      <param name="mode" value="$(arg mode)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="bag" value="$(arg bag)"/>
      <!-- Relative config:= and bag:= are the caller's, not roslaunch's (~/.ros). -->
      <param name="working_dir" value="$(env PWD)"/>
      <rosparam param="learners" subst_value="true">[/$(arg ns)/host_a/learn, /$(arg ns)/host_b/learn]</rosparam>
    </node>
  </group>
</launch>
