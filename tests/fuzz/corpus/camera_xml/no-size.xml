<?xml version="1.0"?>
<root><camera><name>Camera</name>
<model><type>perspectiveProjWithoutDistortion</type><px>320</px><py>320</py><u0>320</u0><v0>240</v0></model>
</camera></root>
