<launch>
  <!-- One evolution run: a sim server, a learner and the evolver, in a namespace of their own.
       The mode files (lamarckian, darwinian, fixed_body_lamarckian, fixed_body_darwinian) include this one. -->
  <arg name="mode" doc="the system: lamarckian, darwinian, fixed_body_lamarckian or fixed_body_darwinian"/>
  <arg name="config" default="$(find lamarck_core)/config/paper.yaml" doc="the experiment file (relative: from the directory roslaunch was started in)"/>
  <arg name="seed" default="1" doc="the run's seed, an integer >= 0"/>
  <arg name="bag" default="$(env PWD)/results/$(arg mode)_$(arg seed).bag" doc="the run's bag; an existing one is resumed"/>
  <arg name="threads" default="0" doc="simulation threads of the sim server; 0: every core"/>
  <!-- The sim servers restart when they fail (respawn), and log to files: one refusing its
       threads would restart again and again unseen. A value that is not an integer >= 0 stops
       roslaunch before it starts anything, with an error that quotes it. -->
  <arg name="checked_threads"
       value="$(eval int(threads) if str(threads).isdigit() else int('threads must be an integer &gt;= 0, not ' + str(threads)))"/>
  <arg name="max_in_flight" default="0" doc="Learn requests in flight at once; 0: a whole generation"/>
  <!-- A seed that is not a non-negative integer makes no namespace of its own (a name such as
       lamarckian_-3 is not a valid one, and every node would abort on it): the evolver, started
       in the namespace <mode>_invalid_seed, refuses it by name. -->
  <arg name="ns" default="$(eval mode + '_' + (str(seed) if str(seed).isdigit() else 'invalid_seed'))" doc="the run's namespace; by default MODE_SEED"/>
  <arg name="progress_min_interval" default="30.0" doc="seconds: at most one progress line this often (when there is news)"/>
  <arg name="progress_max_interval" default="60.0" doc="seconds: at least one progress line this often"/>

  <group ns="$(arg ns)">
    <!-- The sim server and the learner keep only deployment parameters: the settings come with
         each request from the evolver, the only reader of the experiment file. A crashed one is
         started again (respawn); meanwhile its work goes elsewhere or waits for it. -->
    <node pkg="lamarck_sim" type="sim_server" name="sim_server" output="log" respawn="true" respawn_delay="1">
      <param name="threads" value="$(arg checked_threads)"/>
    </node>
    <node pkg="lamarck_learning" type="learner" name="learner" output="log" respawn="true" respawn_delay="1">
      <rosparam param="sim_servers" subst_value="true">[/$(arg ns)/evaluate]</rosparam>
    </node>
    <!-- supervised_evolver: the evolver, started again to resume from its bag if it crashes;
         the launch ends when it ends (its run complete, or an error it would repeat). -->
    <node pkg="lamarck_evolution" type="supervised_evolver" name="evolver" output="screen" required="true">
      <param name="config" value="$(arg config)"/>
      <param name="mode" value="$(arg mode)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="max_in_flight" value="$(arg max_in_flight)"/>
      <param name="bag" value="$(arg bag)"/>
      <!-- Relative config:= and bag:= are the caller's, not roslaunch's (~/.ros). -->
      <param name="working_dir" value="$(env PWD)"/>
      <param name="progress_min_interval" value="$(arg progress_min_interval)"/>
      <param name="progress_max_interval" value="$(arg progress_max_interval)"/>
      <rosparam param="learners" subst_value="true">[/$(arg ns)/learn]</rosparam>
    </node>
  </group>
</launch>
