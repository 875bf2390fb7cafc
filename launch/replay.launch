<launch>
  <!-- Replay an individual of a run's bag in rviz from its recorded motion (no simulation):
         roslaunch lamarck_evolution replay.launch bag:=results/quick/lamarckian_1.bag
         ... rank:=K (the K-th fittest of the last generation; by default the fittest) or id:=N
       rate: times real time; loop: play again until stopped; inherited: the brain as born
       (simulated here with the run's recorded configuration). The physics always come from the
       bag. A relative bag:= is taken from the directory roslaunch was started in. The replay
       publishes the body's hinge angles (NS/joint_states) and its floating base (tf world ->
       NS/core); robot_state_publisher computes the other links (NS/servo_<i>, NS/module_<i>)
       from the body's URDF (NS/robot_description). NS, a namespace of this session's own,
       keeps several replays and watches apart in one ROS graph. -->
  <arg name="bag" doc="the run's bag (relative: from the directory roslaunch was started in)"/>
  <arg name="rank" default="0" doc="the K-th fittest of the last generation (1: the fittest; 0: unset, the fittest)"/>
  <arg name="id" default="-1" doc="the individual with this id (-1: unset)"/>
  <arg name="rate" default="1.0" doc="times real time (0: as fast as possible)"/>
  <arg name="loop" default="true" doc="true: play again from the start until stopped"/>
  <arg name="inherited" default="false" doc="true: the brain as born, before learning (simulated again)"/>
  <arg name="ns" default="replay" doc="the namespace of this replay's topics and frames"/>
  <arg name="frame_rate" default="30.0" doc="frames per simulated second"/>
  <arg name="rviz" default="true" doc="true: open rviz"/>

  <group ns="$(arg ns)">
    <!-- The command runs in roslaunch's own directory, the caller's. -->
    <param name="robot_description"
           command="rosrun lamarck_evolution export_urdf '$(arg bag)' --rank $(arg rank) --id $(arg id) --prefix $(arg ns)/"/>
    <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
      <param name="publish_frequency" value="1000"/>  <!-- every frame, also when played faster -->
    </node>
    <node pkg="lamarck_evolution" type="replay" name="replay" output="screen"
          args="'$(arg bag)' --rank $(arg rank) --id $(arg id) --rate $(arg rate) --loop $(arg loop) --inherited $(arg inherited) --frame-rate $(arg frame_rate) --working-dir '$(env PWD)'"/>
    <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find lamarck_sim)/rviz/watch.rviz"/>
  </group>
</launch>
