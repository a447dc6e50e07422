# One element of every kind (models/constraints.md) on models/arm3d.urdf
# (coordinates yaw, pitch, extend, twist; the tool hangs from the wrist by a
# fixed joint), with time-dependent targets up to t^9. Eleven rows on four
# coordinates: B cannot have full rank, so this is no system to simulate, only
# a set of rows whose emitted terms generated_constraints_test compares with
# the numeric ones (mbgen_add_model(... CONSTRAINTS) in tests/CMakeLists.txt).
constraints:
  - name: plane
    type: point_on_plane
    body: tool
    point: [0.03, 0.01, -0.02]
    normal: [1, 2, -1]
    offset: {polynomial: [0.2, 0.5, -0.3, 0.1, 0.05, -0.02, 0.01, -0.005, 0.002, -0.001]}
  - name: line
    type: point_on_line
    body: wrist
    point: [0.01, 0.02, 0]
    origin: [0.3, 0.1, 0.4]
    direction: [0, 1, 1]
  - name: pin
    type: fixed_point
    body: slide
    point: [0.05, 0, 0.01]
    origin: [0.2, 0, 0.4]
  - name: gear
    type: coupling
    coordinate: twist
    to: yaw
    ratio: 0.5
    offset: 0.1
  - name: reach
    type: prescribed
    coordinate: extend
    position: {start: 0.05, speed: 0.2}
  - name: spin
    type: velocity
    rates: {yaw: 1, twist: -2}
    value: {polynomial: [0.3, 1.0, -0.5]}
  - name: skate
    type: velocity
    body: tool
    point: [0.02, 0, 0]
    direction: [0, 1, 0]
    frame: body
  - name: sweep
    type: velocity
    body: boom
    point: [0.1, 0, 0]
    direction: [0, 0, 1]
    value: {start: 0.1, speed: -0.3}
