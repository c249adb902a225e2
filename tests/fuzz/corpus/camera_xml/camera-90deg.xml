<?xml version="1.0"?>
<!-- The default camera of platoon: 640x480, 90 deg horizontal angle of view (px = py = 320, as
     vpCameraParameters::initFromFov gives), no distortion. Both ViSP models are present so that
     either can be asked for; the distortion model has kud = kdu = 0. -->
<root>
  <camera>
    <name>camera-90deg</name>
    <image_width>640</image_width>
    <image_height>480</image_height>
    <model>
      <type>perspectiveProjWithoutDistortion</type>
      <px>320</px>
      <py>320</py>
      <u0>320</u0>
      <v0>240</v0>
    </model>
    <model>
      <type>perspectiveProjWithDistortion</type>
      <px>320</px>
      <py>320</py>
      <u0>320</u0>
      <v0>240</v0>
      <kud>0</kud>
      <kdu>0</kdu>
    </model>
  </camera>
</root>
