<!-- One follower on a real robot's topics, in the robot's namespace:
       ROS_PACKAGE_PATH=build/ros roslaunch ros/launch/follower_on_robot.launch robot:=robot2 index:=2 \
           image:=/robot2/usb_cam/image_raw cmd_vel:=/robot2/cmd_vel camera_file:=calib/my-camera.xml
     The camera model comes from the image's camera_info (the topic beside the image), unless
     camera_file (ViSP .xml or OpenCV .yml) is given. Real robots run on wall time: use_sim_time
     stays false unless a bag is played with clock:=true. -->
<launch>
  <arg name="robot" default="robot1"/>        <!-- namespace -->
  <arg name="index" default="1"/>             <!-- place in the platoon, >= 1; tracks tag id index - 1 -->
  <arg name="scenario" default="$(dirname)/../../data/scenarios/paper.yaml"/>
  <arg name="image" default="camera/image_raw"/>
  <arg name="cmd_vel" default="cmd_vel"/>
  <arg name="camera_file" default=""/>
  <arg name="camera_name" default=""/>
  <arg name="clock" default="false"/>         <!-- true: follow /clock (rosbag play -(-)clock) -->
  <arg name="rectified" default="false"/>     <!-- true for an image_rect topic: the CameraInfo's P, no undistortion -->

  <param name="/use_sim_time" value="true" if="$(arg clock)"/>  <!-- untouched otherwise: the robot's master is shared -->
  <group ns="$(arg robot)">
    <node pkg="platoon_ros" type="platoon_follower" name="platoon_follower" output="screen">
      <param name="index" value="$(arg index)"/>
      <param name="rectified" value="$(arg rectified)"/>
      <param name="scenario" value="$(arg scenario)"/>
      <param name="camera_file" value="$(arg camera_file)" if="$(eval arg('camera_file') != '')"/>
      <param name="camera_name" value="$(arg camera_name)" if="$(eval arg('camera_name') != '')"/>
      <remap from="camera/image_raw" to="$(arg image)"/>
      <remap from="cmd_vel" to="$(arg cmd_vel)"/>
    </node>
  </group>
</launch>
