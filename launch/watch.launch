<launch>
  <!-- Watch a robot walk in rviz, again and again until stopped (loop:=false: once; rviz stays):
         roslaunch lamarck_evolution watch.launch robot:=$(rospack find lamarck_core)/config/robots/spider.yaml speed:=1
       The sim server publishes the body's hinge angles (joint_states) and its floating base
       (tf world -> core); robot_state_publisher computes the other links from the body's URDF
       (robot_description, from export_urdf). Relative paths (robot:=, config:=) are taken
       from the directory roslaunch was started in. -->
  <arg name="robot" default="$(find lamarck_core)/config/robots/plus.yaml" doc="the robot file (relative: from the directory roslaunch was started in)"/>
  <arg name="config" default="$(find lamarck_core)/config/paper.yaml" doc="the configuration file (relative: as robot)"/>
  <arg name="speed" default="1.0" doc="times real time (0: as fast as possible)"/>
  <arg name="loop" default="true" doc="true: walk again until stopped; false: once, rviz stays"/>
  <arg name="rviz" default="true" doc="true: open rviz"/>

  <!-- The command runs in roslaunch's own directory, the caller's. -->
  <param name="robot_description" command="rosrun lamarck_sim export_urdf '$(arg robot)' --config '$(arg config)'"/>
  <!-- The watch command sends the config's settings with its request. -->
  <node pkg="lamarck_sim" type="sim_server" name="sim_server" output="screen">
    <param name="threads" value="1"/>
  </node>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
    <param name="publish_frequency" value="1000"/>  <!-- every frame of the walk -->
  </node>
  <node pkg="lamarck_sim" type="watch" name="watch" output="screen"
        args="'$(arg robot)' --speed $(arg speed) --config '$(arg config)' --loop $(arg loop) --working-dir '$(env PWD)'"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find lamarck_sim)/rviz/watch.rviz"/>
</launch>
