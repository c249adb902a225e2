<?xml version="1.0"?>
<root>
  <camera>
    <name>povray</name>
    <image_width>640</image_width>
    <image_height>480</image_height>
    <model>
      <type>perspectiveProjWithoutDistortion</type>
      <px>320</px>
      <py>320</py>
      <u0>319.5</u0>
      <v0>239.5</v0>
    </model>
  </camera>
</root>
