<launch>
  <!-- A lamarckian run: roslaunch launch/lamarckian.launch seed:=3 config:=$(pwd)/config/quick.yaml -->
  <arg name="config" default="$(dirname)/../config/paper.yaml"/>
  <arg name="seed" default="1"/>
  <arg name="bag" default="$(env PWD)/results/lamarckian_$(arg seed).bag"/>
  <arg name="threads" default="0"/>
  <include file="$(dirname)/experiment.launch">
    <arg name="mode" value="lamarckian"/>
    <arg name="config" value="$(arg config)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="bag" value="$(arg bag)"/>
    <arg name="threads" value="$(arg threads)"/>
  </include>
</launch>
