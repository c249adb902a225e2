<!-- Followers n, n-1, ..., 1, each a platoon_follower in /robotI (included by platoon_sim.launch;
     roslaunch has no loop, so the file includes itself for n - 1). -->
<launch>
  <arg name="n"/>
  <arg name="scenario"/>
  <group ns="robot$(arg n)">
    <node pkg="platoon_ros" type="platoon_follower" name="platoon_follower" output="log" required="true">
      <param name="scenario" value="$(arg scenario)"/>
    </node>
  </group>
  <include file="$(dirname)/followers.launch" if="$(eval arg('n') > 1)">
    <arg name="n" value="$(eval arg('n') - 1)"/>
    <arg name="scenario" value="$(arg scenario)"/>
  </include>
</launch>
