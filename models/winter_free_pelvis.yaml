# winter_free_pelvis: Winter's walking subject with a free pelvis: the right half of
# head-arms-trunk (1/2 HAT) on a planar free joint from the ground, and the right
# leg of models/winter_leg.yaml (thigh, shank, foot) at its hip. For the pelvis
# residuals of `mbgen gait`: the generalized forces on the three free coordinates
# are the load the rest of the body must put on the modelled half to make it move
# as Winter measured.
#
# Why the 1/2 HAT and not a pelvis: Winter's data have no pelvis segment. The
# trunk, head, arms and pelvis are one rigid segment, HAT, above the hips; it is
# split into two halves, one carried by each leg (Table A.3(d) and A.6 tabulate
# the right half, 1/2 HAT). It is the only trunk segment with measured CoM
# position, velocity and acceleration, angle, rate and angular acceleration, and
# with mass and inertia (data/winter/subject_parameters.csv). A pelvis alone would
# need parameters and kinematics that the data do not have.
#
# Source of every inertial number: data/winter/subject_parameters.csv (Winter,
# Biomechanics and Motor Control of Human Movement, 4th ed., Appendix A; the
# 56.7 kg subject):
#   1/2 HAT 19.22 kg (0.339 M), I 1.05 kg m^2 (from Table A.6), CoM 0.2943 m from
#           the greater trochanter along the hip -> rib-cage marker line
#   thigh, shank, foot: as models/winter_leg.yaml (same masses, inertias, CoMs,
#           lengths and body frames)
#
# Frames: x forward, y up, z out of the page; every hinge turns about +z and
# gravity is (0, -9.81, 0). The 1/2 HAT's frame has its origin at the 1/2 HAT CoM
# and its x axis along the hip -> rib-cage line, so its world angle is Winter's
# theta_HAT itself, and the hip lies 0.2943 m along -x. The leg's body x axes run
# from the proximal joint to the distal end, as in winter_leg (world angle
# theta - 180 deg); the hip joint's origin is turned by 180 deg so that the hip
# angle is Winter's (Table A.4: theta_thigh - theta_HAT, flexion +).
#
# Coordinates q (12):
#   pelvis_tx, pelvis_ty  world position of the 1/2 HAT CoM (free2d joint `pelvis`:
#                   translations along the ground's x and y)
#   pelvis_rz       world angle of the 1/2 HAT (= theta_HAT, Table A.3(d))
#   hip_x, hip_y    phantom translations of the hip centre, in 1/2 HAT axes
#   hip             relative hip angle (theta_thigh - theta_HAT)
#   knee_x, knee_y, knee, ankle_x, ankle_y, ankle   as in winter_leg
# The phantom sliders are massless; locked at 0 they give the rigid segment
# lengths, and their generalized forces are the joint reaction forces on the
# distal part, in the parent's axes. `mbgen gait` drives them as winter_leg's
# `--joint-centres com` mode does, so that every CoM follows Table A.3.
#
# The free coordinates' generalized forces: tau_pelvis_tx, tau_pelvis_ty = the
# force (N, world axes) and tau_pelvis_rz = the moment (N m, CCW) about the 1/2 HAT
# CoM that the unmodelled rest of the body (the left half of HAT, through it the
# left leg) applies to the 1/2 HAT.
#
# Inertia tensors: only Izz (about +z) enters the planar dynamics. Iyy = Izz
# and Ixx = Izz / 100 make a valid 3D tensor (triangle inequality holds).
name: winter_free_pelvis
gravity: [0, -9.81, 0]

bodies:
  - name: ground
  - name: half_hat
    mass: 19.22
    com: [0, 0, 0]
    inertia: {ixx: 0.0105, iyy: 1.05, izz: 1.05}
  - name: hip_slider_x
  - name: hip_slider_y
  - name: thigh
    mass: 5.67
    com: [0.1357888, 0, 0]
    inertia: {ixx: 0.000535, iyy: 0.0535, izz: 0.0535}
  - name: knee_slider_x
  - name: knee_slider_y
  - name: shank
    mass: 2.665
    com: [0.1804744, 0, 0]
    inertia: {ixx: 0.00035, iyy: 0.0350, izz: 0.0350}
  - name: ankle_slider_x
  - name: ankle_slider_y
  - name: foot
    mass: 0.794
    com: [0.0606, 0, 0]
    inertia: {ixx: 0.000028, iyy: 0.0028, izz: 0.0028}

joints:
  - {name: pelvis, type: free2d, parent: ground, child: half_hat, axis: [0, 0, 1]}
  - {name: hip_x, type: prismatic, parent: half_hat, child: hip_slider_x, axis: [1, 0, 0], origin: {xyz: [-0.2943, 0, 0]}}
  - {name: hip_y, type: prismatic, parent: hip_slider_x, child: hip_slider_y, axis: [0, 1, 0]}
  - {name: hip, type: revolute, parent: hip_slider_y, child: thigh, axis: [0, 0, 1], origin: {rpy_deg: [0, 0, 180]}}
  - {name: knee_x, type: prismatic, parent: thigh, child: knee_slider_x, axis: [1, 0, 0], origin: {xyz: [0.3136, 0, 0]}}
  - {name: knee_y, type: prismatic, parent: knee_slider_x, child: knee_slider_y, axis: [0, 1, 0]}
  - {name: knee, type: revolute, parent: knee_slider_y, child: shank, axis: [0, 0, 1]}
  - {name: ankle_x, type: prismatic, parent: shank, child: ankle_slider_x, axis: [1, 0, 0], origin: {xyz: [0.4168, 0, 0]}}
  - {name: ankle_y, type: prismatic, parent: ankle_slider_x, child: ankle_slider_y, axis: [0, 1, 0]}
  - {name: ankle, type: revolute, parent: ankle_slider_y, child: foot, axis: [0, 0, 1]}

coordinates: [pelvis, hip_x, hip_y, hip, knee_x, knee_y, knee, ankle_x, ankle_y, ankle]
