<launch>
  <!-- Watch a robot walk in rviz:
       roslaunch launch/watch.launch robot:=$(pwd)/config/robots/spider.yaml speed:=1 -->
  <arg name="robot" default="$(dirname)/../config/robots/plus.yaml"/>
  <arg name="config" default="$(dirname)/../config/paper.yaml"/>
  <arg name="speed" default="1.0"/>
  <arg name="rviz" default="true"/>

  <node pkg="lamarck_sim" type="sim_server" name="sim_server" output="screen">
    <param name="config" value="$(arg config)"/>
    <param name="threads" value="1"/>
  </node>
  <node pkg="lamarck_sim" type="watch" name="watch" output="screen" required="true"
        args="$(arg robot) --speed $(arg speed) --config $(arg config)"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find lamarck_sim)/rviz/watch.rviz"/>
</launch>
