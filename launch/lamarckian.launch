<launch>
  <!-- A lamarckian run: roslaunch lamarck_evolution lamarckian.launch seed:=3 config:=$(rospack find lamarck_core)/config/quick.yaml -->
  <arg name="config" default="$(find lamarck_core)/config/paper.yaml" doc="the experiment file (relative: from the directory roslaunch was started in)"/>
  <arg name="seed" default="1" doc="the run's seed, an integer >= 0"/>
  <arg name="bag" default="$(env PWD)/results/lamarckian_$(arg seed).bag" doc="the run's bag; an existing one is resumed"/>
  <arg name="threads" default="0" doc="simulation threads of the sim server; 0: every core"/>
  <arg name="max_in_flight" default="0" doc="Learn requests in flight at once; 0: a whole generation"/>
  <include file="$(find lamarck_evolution)/launch/experiment.launch">
    <arg name="mode" value="lamarckian"/>
    <arg name="config" value="$(arg config)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="bag" value="$(arg bag)"/>
    <arg name="threads" value="$(arg threads)"/>
    <arg name="max_in_flight" value="$(arg max_in_flight)"/>
  </include>
</launch>
