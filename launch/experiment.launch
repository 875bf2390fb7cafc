<launch>
  <!-- One evolution run: a sim server, a learner and the evolver, in a namespace of their own.
       The mode files (lamarckian, darwinian, fixed_body_lamarckian, fixed_body_darwinian) include this one. -->
  <arg name="mode"/>
  <arg name="config" default="$(find lamarck_core)/config/paper.yaml"/>
  <arg name="seed" default="1"/>
  <arg name="bag" default="$(env PWD)/results/$(arg mode)_$(arg seed).bag"/>
  <arg name="threads" default="0"/>        <!-- sim threads; 0: the machine's cores -->
  <arg name="ns" default="$(arg mode)_$(arg seed)"/>

  <group ns="$(arg ns)">
    <node pkg="lamarck_sim" type="sim_server" name="sim_server" output="log">
      <param name="config" value="$(arg config)"/>
      <param name="threads" value="$(arg threads)"/>
    </node>
    <node pkg="lamarck_learning" type="learner" name="learner" output="log">
      <param name="config" value="$(arg config)"/>
      <rosparam param="sim_servers" subst_value="true">[/$(arg ns)/evaluate]</rosparam>
    </node>
    <node pkg="lamarck_evolution" type="evolver" name="evolver" output="screen" required="true">
      <param name="config" value="$(arg config)"/>
      <param name="mode" value="$(arg mode)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="bag" value="$(arg bag)"/>
      <rosparam param="learners" subst_value="true">[/$(arg ns)/learn]</rosparam>
    </node>
  </group>
</launch>
