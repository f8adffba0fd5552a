<?xml version="1.0"?>
<!-- Defect: the root element is not <robot>. -->
<sdf version="1.6">
  <model name="cartpole"/>
</sdf>
