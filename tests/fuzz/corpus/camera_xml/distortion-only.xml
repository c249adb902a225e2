<?xml version="1.0"?>
<root><camera><name>Camera</name><image_width>64</image_width><image_height>48</image_height>
<model><type>perspectiveProjWithDistortion</type><px>40</px><py>40</py><u0>32</u0><v0>24</v0><kud>0.2</kud><kdu>-0.2</kdu></model>
</camera></root>
