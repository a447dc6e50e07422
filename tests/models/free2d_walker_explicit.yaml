# free2d_walker.yaml with its free2d joint written out by hand: slides along x
# and z between massless bodies, then the hinge about y.
bodies:
  - name: ground
  - name: px
  - name: pz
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
  - {name: pelvis_tx, type: prismatic, parent: ground, child: px, axis: [1, 0, 0], origin: {xyz: [0, 0, 0.9]}}
  - {name: pelvis_tz, type: prismatic, parent: px, child: pz, axis: [0, 0, 1]}
  - {name: pelvis_ry, type: revolute, parent: pz, child: pelvis, axis: [0, 1, 0]}
  - {name: hip_l, type: revolute, parent: pelvis, child: thigh_l, axis: [0, 1, 0], origin: {xyz: [0, 0.08, -0.05]}}
  - {name: knee_l, type: revolute, parent: thigh_l, child: shank_l, axis: [0, 1, 0], origin: {xyz: [0, 0, -0.42]}}
  - {name: hip_r, type: revolute, parent: pelvis, child: thigh_r, axis: [0, 1, 0], origin: {xyz: [0, -0.08, -0.05]}}
  - {name: knee_r, type: revolute, parent: thigh_r, child: shank_r, axis: [0, 1, 0], origin: {xyz: [0, 0, -0.42]}}
