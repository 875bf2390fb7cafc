<launch>
  <!-- Replay an individual of a run's bag in rviz from its recorded motion (no simulation):
         roslaunch lamarck_evolution replay.launch bag:=$(pwd)/results/quick/lamarckian_1.bag
         ... best:=true (the default: the fittest of the last generation), rank:=K, or id:=N
       rate: times real time; loop: play again until stopped; inherited: the brain as born
       (simulated here with the run's recorded configuration). The physics always come from the
       bag. Frames are named NS/module_<i> (ns: a namespace of this session's own), so that
       several replays and watches can share one ROS graph. -->
  <arg name="bag"/>
  <arg name="best" default="true"/>
  <arg name="rank" default="0"/>
  <arg name="id" default="-1"/>
  <arg name="rate" default="1.0"/>
  <arg name="loop" default="true"/>
  <arg name="inherited" default="false"/>
  <arg name="ns" default="replay"/>
  <arg name="rviz" default="true"/>

  <group ns="$(arg ns)">
    <node pkg="lamarck_evolution" type="replay" name="replay" output="screen"
          args="$(arg bag) --rank $(arg rank) --id $(arg id) --rate $(arg rate) --loop $(arg loop) --inherited $(arg inherited)"/>
    <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find lamarck_sim)/rviz/watch.rviz"/>
  </group>
</launch>
