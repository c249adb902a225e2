<?xml version="1.0"?>
<root>
  <!--This file stores intrinsic camera parameters used
   in the vpCameraParameters Class of ViSP available
   at https://visp.inria.fr/download/ .
   It can be read with the parse method of
   the vpXmlParserCamera class.-->
  <camera>
    <!--Name of the camera-->
    <name>example</name>
    <!--Size of the image on which camera calibration was performed-->
    <image_width>640</image_width>
    <image_height>480</image_height>
    <!--Intrinsic camera parameters computed for each projection model-->
    <model>
      <!--Projection model type-->
      <type>perspectiveProjWithoutDistortion</type>
      <!--Pixel ratio-->
      <px>411.45962643067952</px>
      <py>415.01156621141905</py>
      <!--Principal point-->
      <u0>323.81550093289491</u0>
      <v0>238.18512758442722</v0>
    </model>
    <!--Additional information-->
    <additional_information>
      <calibration>
        <images>15</images>
        <pattern>chessboard 9x6, 0.03 m</pattern>
        <rms_px_without_distortion>0.261659</rms_px_without_distortion>
        <rms_px_with_distortion>0.0648436</rms_px_with_distortion>
      </calibration>
    </additional_information>
    <model>
      <!--Projection model type-->
      <type>perspectiveProjWithDistortion</type>
      <!--Pixel ratio-->
      <px>399.49870773766378</px>
      <py>401.75244130834045</py>
      <!--Principal point-->
      <u0>322.16825467683077</u0>
      <v0>238.34423178924106</v0>
      <!--Undistorted to distorted distortion parameter-->
      <kud>-0.12229337289846616</kud>
      <!--Distorted to undistorted distortion parameter-->
      <kdu>0.1546788509841395</kdu>
    </model>
  </camera>
</root>
