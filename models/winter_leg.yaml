# winter_leg: Winter's walking subject's right leg (thigh, shank, foot), planar,
# for route 2 of `mbgen gait` (inverse dynamics through the generated model).
#
# Source of every inertial number: data/winter/subject_parameters.csv (Winter,
# Biomechanics and Motor Control of Human Movement, 4th ed., Appendix A; the
# 56.7 kg subject). Masses and I about the CoM are that file's least-squares
# fits to Table A.5; lengths are its mean filtered-marker distances; CoMs are
# at its fractions from the proximal marker:
#   thigh 5.67 kg, I 0.0535 kg m^2, hip->knee 0.3136 m, CoM 0.433 -> 0.135789 m
#   shank 2.665 kg, I 0.0350 kg m^2, knee->ankle 0.4168 m, CoM 0.433 -> 0.180474 m
#   foot  0.794 kg, I 0.0028 kg m^2, CoM at 0.50 of ankle->MT5 (0.1212 m) -> 0.0606 m
#
# Frames: x forward, y up, z out of the page; every hinge turns about +z and
# gravity is (0, -9.81, 0). Each segment's body x axis runs from its proximal
# joint towards its distal end (for the foot: ankle -> fifth metatarsal head),
# so the body's world angle is Winter's segment angle theta - 180 deg.
#
# Coordinates q (9):
#   hip_x, hip_y    world position of the hip joint centre (massless sliders)
#   thigh           ABSOLUTE thigh angle (world angle of the thigh's x axis,
#                   = theta_thigh - 180 deg): the sliders do not rotate, so its
#                   generalized force is the moment on the thigh at the hip
#   knee_x, knee_y  phantom translations of the knee centre, in thigh axes
#   knee            relative knee angle (theta_leg - theta_thigh)
#   ankle_x, ankle_y  phantom translations of the ankle centre, in shank axes
#   ankle           relative ankle angle (theta_foot - theta_leg)
# The phantom sliders are massless. At q = 0 they are locked (fixed segment
# lengths); their generalized forces are the joint reaction forces on the
# distal part (in the parent segment's axes), whatever their q.
#
# How `mbgen gait --joint-centres` chooses q from Winter's data (details and
# RMS tables in data/winter/README.md; worst RMS vs Table A.5 per joint and phase):
#   com (default)  each body's origin placed so that its CoM (com below) follows
#                  the Table A.3 CoM at Winter's angle; the phantoms take up the
#                  changing marker distances; moments moved to the markers.
#                  Equals route 1: 0.14 N m, 0.05 N.
#   markers        hip, knee, ankle origins on the markers: the rigid segments
#                  miss Winter's CoMs by up to 10 mm: 1.15 N m, 2.83 N.
#   fixed          hip on its marker, phantoms at 0: 2.21 N m, 5.65 N.
#
# Inertia tensors: only Izz (about +z) enters the planar dynamics. Iyy = Izz
# and Ixx = Izz / 100 make a valid 3D tensor (triangle inequality holds).
name: winter_leg
gravity: [0, -9.81, 0]

bodies:
  - name: ground
  - name: pelvis_x
  - name: pelvis_y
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
  - {name: hip_x, type: prismatic, parent: ground, child: pelvis_x, axis: [1, 0, 0]}
  - {name: hip_y, type: prismatic, parent: pelvis_x, child: pelvis_y, axis: [0, 1, 0]}
  - {name: thigh, type: revolute, parent: pelvis_y, child: thigh, axis: [0, 0, 1]}
  - {name: knee_x, type: prismatic, parent: thigh, child: knee_slider_x, axis: [1, 0, 0], origin: {xyz: [0.3136, 0, 0]}}
  - {name: knee_y, type: prismatic, parent: knee_slider_x, child: knee_slider_y, axis: [0, 1, 0]}
  - {name: knee, type: revolute, parent: knee_slider_y, child: shank, axis: [0, 0, 1]}
  - {name: ankle_x, type: prismatic, parent: shank, child: ankle_slider_x, axis: [1, 0, 0], origin: {xyz: [0.4168, 0, 0]}}
  - {name: ankle_y, type: prismatic, parent: ankle_slider_x, child: ankle_slider_y, axis: [0, 1, 0]}
  - {name: ankle, type: revolute, parent: ankle_slider_y, child: foot, axis: [0, 0, 1]}

coordinates: [hip_x, hip_y, thigh, knee_x, knee_y, knee, ankle_x, ankle_y, ankle]
