<launch>
  <!-- Watch a robot walk in rviz:
       roslaunch lamarck_evolution watch.launch robot:=$(rospack find lamarck_core)/config/robots/spider.yaml speed:=1 -->
  <arg name="robot" default="$(find lamarck_core)/config/robots/plus.yaml"/>
  <arg name="config" default="$(find lamarck_core)/config/paper.yaml"/>
  <arg name="speed" default="1.0"/>
  <arg name="rviz" default="true"/>

  <!-- The watch command sends the config's settings with its request. -->
  <node pkg="lamarck_sim" type="sim_server" name="sim_server" output="screen">
    <param name="threads" value="1"/>
  </node>
  <node pkg="lamarck_sim" type="watch" name="watch" output="screen" required="true"
        args="$(arg robot) --speed $(arg speed) --config $(arg config)"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find lamarck_sim)/rviz/watch.rviz"/>
</launch>
