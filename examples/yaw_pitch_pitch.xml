<!-- A spatial 3-joint arm for trying `mpm render` in perspective: a yaw joint about z on a
     post, then a shoulder and an elbow pitching about y, links along +x at q = 0, site "ee"
     at the tip; a floor, a table and a ball. The same arm as tests/support/yaw_pitch_arm.h. -->
<mujoco model="yaw_pitch_pitch">
  <compiler angle="degree"/>
  <visual>
    <headlight ambient="0.3 0.3 0.3" diffuse="0.5 0.5 0.5"/>
  </visual>
  <worldbody>
    <light name="sun" pos="0.5 -0.5 3" dir="-0.1 0.1 -1" diffuse="0.6 0.6 0.6"/>
    <geom name="floor" type="plane" size="2 2 0.1" rgba="0.85 0.85 0.82 1"/>
    <geom name="table" type="box" size="0.25 0.35 0.02" pos="0.55 0.1 0.35" rgba="0.6 0.42 0.25 1"/>
    <geom name="ball" type="sphere" size="0.08" pos="0.4 -0.45 0.5" rgba="0.25 0.4 0.85 1"/>
    <body name="base" pos="0 0 0.1">
      <joint name="yaw" type="hinge" axis="0 0 1" limited="false"/>
      <geom name="post" type="cylinder" size="0.05 0.05" pos="0 0 0.05"/>
      <body name="upper" pos="0 0 0.15">
        <joint name="shoulder" type="hinge" axis="0 1 0" limited="true" range="-90 90"/>
        <geom name="upper_link" type="capsule" size="0.04" fromto="0 0 0 0.5 0 0" rgba="0.9 0.55 0.2 1"/>
        <body name="fore" pos="0.5 0 0">
          <joint name="elbow" type="hinge" axis="0 1 0" limited="true" range="-150 150"/>
          <geom name="fore_link" type="capsule" size="0.035" fromto="0 0 0 0.4 0 0" rgba="0.9 0.55 0.2 1"/>
          <site name="ee" pos="0.4 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
