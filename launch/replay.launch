<launch>
  <!-- Replay an individual of a run's bag in rviz from its recorded motion (no simulation):
         roslaunch lamarck_evolution replay.launch bag:=results/quick/lamarckian_1.bag
         ... best:=true (the default: the fittest of the last generation), rank:=K, or id:=N
       rate: times real time; loop: play again until stopped; inherited: the brain as born
       (simulated here with the run's recorded configuration). The physics always come from the
       bag. A relative bag:= is taken from the directory roslaunch was started in. The replay
       publishes the body's hinge angles (NS/joint_states) and its floating base (tf world ->
       NS/core); robot_state_publisher computes the other links (NS/servo_<i>, NS/module_<i>)
       from the body's URDF (NS/robot_description). NS, a namespace of this session's own,
       keeps several replays and watches apart in one ROS graph. -->
  <arg name="bag"/>
  <arg name="best" default="true"/>
  <arg name="rank" default="0"/>
  <arg name="id" default="-1"/>
  <arg name="rate" default="1.0"/>
  <arg name="loop" default="true"/>
  <arg name="inherited" default="false"/>
  <arg name="ns" default="replay"/>
  <arg name="frame_rate" default="30.0"/>
  <arg name="rviz" default="true"/>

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
