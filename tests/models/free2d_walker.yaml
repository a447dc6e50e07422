# A planar walker whose pelvis moves freely in the sagittal plane (a free2d joint
# from the ground: slides along x and z, then the rotation about y), with two
# two-segment legs. free2d_walker_explicit.yaml writes the three coordinates out.
bodies:
  - name: ground
  - name: pelvis
    mass: 10.0
    com: [0, 0, 0.05]
    inertia: {ixx: 0.1, iyy: 0.08, izz: 0.09, ixy: 0, ixz: 0, iyz: 0}
  - name: thigh_l
    mass: 7.0
    com: [0, 0, -0.18]
    inertia: {ixx: 0.11, iyy: 0.11, izz: 0.02, ixy: 0, ixz: 0, iyz: 0}
  - name: shank_l
    mass: 3.2
    com: [0, 0, -0.19]
    inertia: {ixx: 0.05, iyy: 0.05, izz: 0.005, ixy: 0, ixz: 0, iyz: 0}
  - name: thigh_r
    mass: 7.0
    com: [0, 0, -0.18]
    inertia: {ixx: 0.11, iyy: 0.11, izz: 0.02, ixy: 0, ixz: 0, iyz: 0}
  - name: shank_r
    mass: 3.2
    com: [0, 0, -0.19]
    inertia: {ixx: 0.05, iyy: 0.05, izz: 0.005, ixy: 0, ixz: 0, iyz: 0}
joints:
  - {name: pelvis, type: free2d, parent: ground, child: pelvis, origin: {xyz: [0, 0, 0.9]}}
  - {name: hip_l, type: revolute, parent: pelvis, child: thigh_l, axis: [0, 1, 0], origin: {xyz: [0, 0.08, -0.05]}}
  - {name: knee_l, type: revolute, parent: thigh_l, child: shank_l, axis: [0, 1, 0], origin: {xyz: [0, 0, -0.42]}}
  - {name: hip_r, type: revolute, parent: pelvis, child: thigh_r, axis: [0, 1, 0], origin: {xyz: [0, -0.08, -0.05]}}
  - {name: knee_r, type: revolute, parent: thigh_r, child: shank_r, axis: [0, 1, 0], origin: {xyz: [0, 0, -0.42]}}
