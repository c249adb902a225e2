<!-- A simulated platoon over ROS: the simulator node and one platoon_follower per vehicle, each in
     its own namespace (/robot1 ... /robotN), on simulated time (/clock from the simulator).
       ROS_PACKAGE_PATH=build/ros roslaunch ros/launch/platoon_sim.launch [followers:=3] [lockstep:=true]
     Free running (the default here) keeps real time: watch `rostopic hz /robot1/cmd_vel`. The void
     scene is the default because the room scene costs 15-50 ms a frame on 2 cores, too slow for three
     cameras at 30 Hz in real time; lockstep runs any scene, as fast as it renders. -->
<launch>
  <arg name="followers" default="3"/>
  <arg name="scenario" default="$(dirname)/../../data/scenarios/paper.yaml"/>
  <arg name="duration" default=""/>      <!-- simulated time [s]; empty: the scenario's -->
  <arg name="lockstep" default="false"/>
  <arg name="scene" default="void"/>     <!-- render.scene: void | room -->
  <arg name="output" default="results/ros-platoon"/>

  <param name="/use_sim_time" value="true"/>
  <node pkg="platoon_ros" type="platoon_sim" name="platoon_sim" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="followers" value="$(arg followers)"/>
    <param name="duration_s" value="$(arg duration)" if="$(eval arg('duration') != '')"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="render/scene" value="$(arg scene)"/>
    <param name="output" value="$(arg output)"/>
    <param name="force" value="true"/>
  </node>
  <include file="$(dirname)/followers.launch">
    <arg name="n" value="$(arg followers)"/>
    <arg name="scenario" value="$(arg scenario)"/>
  </include>
</launch>
