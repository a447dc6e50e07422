# Rows on models/mimic_hand.urdf and its full twin, some on the mimic joints: the
# thumb's tip on a moving plane, the right finger (a mimic) geared to the wrist,
# and a velocity row on the thumb (a mimic) and the shoulder. mimic_joint_test
# compares the reduced model's constraint_* with the full model's, projected.
constraints:
  - name: tip
    type: point_on_plane
    body: thumb_link
    point: [0.02, 0.01, 0.03]
    normal: [1, 2, -1]
    offset: {polynomial: [0.2, 0.5, -0.3]}
  - name: gear
    type: coupling
    coordinate: finger_r
    to: wrist
    ratio: 0.5
    offset: 0.1
  - name: spin
    type: velocity
    rates: {thumb: 1, shoulder: -2}
    value: {polynomial: [0.3, 1.0, -0.5]}
