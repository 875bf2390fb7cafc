<launch>
  <!-- Replay an individual of a run's bag in rviz:
       roslaunch lamarck_evolution replay.launch bag:=$(pwd)/results/quick/lamarckian_1.bag id:=12 config:=$(rospack find lamarck_core)/config/quick.yaml
       config must be the run's configuration (the physics are the sim server's). -->
  <arg name="bag"/>
  <arg name="id"/>
  <arg name="config" default="$(find lamarck_core)/config/paper.yaml"/>
  <arg name="speed" default="1.0"/>
  <arg name="rviz" default="true"/>

  <node pkg="lamarck_sim" type="sim_server" name="sim_server" output="screen">
    <param name="config" value="$(arg config)"/>
    <param name="threads" value="1"/>
  </node>
  <node pkg="lamarck_evolution" type="replay.py" name="replay" output="screen" required="true"
        args="$(arg bag) $(arg id) --speed $(arg speed)"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find lamarck_sim)/rviz/watch.rviz"/>
</launch>
