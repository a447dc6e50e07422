# chinup14: the chin-up paper's 14-DOF human body hanging from a bar.
#
# Planar in the world x-z plane: x forward, z up, every hinge about +y,
# gravity (0, 0, -9.81). The bar is the world y axis through the origin.
# At q = 0 the body hangs straight down: hands at the origin, arms straight
# up above the shoulders (hand -> wrist -> elbow -> shoulder going down -z),
# head up (+z) from the shoulders, trunk and legs down, feet forward (+x).
#
# Segments are scaled from de Leva (1996) Table 4 for the chosen subject
# (see models/README.md, "segment"). Mapping of bodies to table rows:
#   hands        hand WJC-MET3, both hands as one body; frame at MET3 (the grip axis)
#   forearms     forearm EJC-WJC, both; frame at WJC
#   upper_arms   upper arm SJC-EJC, both; frame at EJC
#   head         alternative head row VERT-CERV; frame at CERV, put at shoulder
#                level (the neck joint is at the SJC of the upper arms)
#   upper_trunk  upper + middle trunk, SUPR-XYPH-OMPH, one rigid body; frame at
#                SUPR, which is put at the shoulder joint centres (SJC)
#   lower_trunk  lower trunk OMPH-MIDH; frame at OMPH
#   thigh_*      thigh HJC-KJC; both hips at MIDH (no lateral offset: planar)
#   shank_*      shank KJC-LMAL; the ankle is LMAL
#   foot_*       foot HEEL-TTIP along +x; frame at the ankle with the heel
#                placed at the ankle, so the CoM lies 44.15 % of the foot length
#                in front of the ankle (the heel's real offset behind and below
#                the malleolus is ignored: no table value exists for it)
# Mass check (de Leva, % of body mass): head 6.94 + trunk 15.96 + 16.33 + 11.17
#   + 2 x (2.71 + 1.62 + 0.61) + 2 x (14.16 + 4.33 + 1.37) = 100.00, so the
#   total mass equals the subject's body mass.

subjects:
  A: {sex: male, height: 1.83, mass: 69}
  B: {sex: male, height: 1.76, mass: 67}
  C: {sex: male, height: 1.64, mass: 60}
default_subject: C

bodies:
  - name: bar                 # root, the world
  - name: slider_x            # massless bodies carrying the hands' translation
  - name: slider_z
  - name: hands
    segment: {deleva: hand, from: MET3, to: WJC, axis: [0, 0, -1], medio_lateral: [0, 1, 0], count: 2}
  - name: forearms
    segment: {deleva: forearm, from: WJC, to: EJC, axis: [0, 0, -1], medio_lateral: [0, 1, 0], count: 2}
  - name: upper_arms
    segment: {deleva: upper_arm, from: EJC, to: SJC, axis: [0, 0, -1], medio_lateral: [0, 1, 0], count: 2}
  - name: head
    segment: {deleva: head, from: CERV, to: VERT, axis: [0, 0, 1], medio_lateral: [0, 1, 0]}
  - name: upper_trunk
    segment: {deleva: [upper_trunk, middle_trunk], from: SUPR, to: OMPH, axis: [0, 0, -1], medio_lateral: [0, 1, 0]}
  - name: lower_trunk
    segment: {deleva: lower_trunk, from: OMPH, to: MIDH, axis: [0, 0, -1], medio_lateral: [0, 1, 0]}
  - name: thigh_l
    segment: {deleva: thigh, from: HJC, to: KJC, axis: [0, 0, -1], medio_lateral: [0, 1, 0]}
  - name: shank_l
    segment: {deleva: shank, from: KJC, to: LMAL, axis: [0, 0, -1], medio_lateral: [0, 1, 0]}
  - name: foot_l
    segment: {deleva: foot, from: HEEL, to: TTIP, axis: [1, 0, 0], medio_lateral: [0, 1, 0]}
  - name: thigh_r
    segment: {deleva: thigh, from: HJC, to: KJC, axis: [0, 0, -1], medio_lateral: [0, 1, 0]}
  - name: shank_r
    segment: {deleva: shank, from: KJC, to: LMAL, axis: [0, 0, -1], medio_lateral: [0, 1, 0]}
  - name: foot_r
    segment: {deleva: foot, from: HEEL, to: TTIP, axis: [1, 0, 0], medio_lateral: [0, 1, 0]}

joints:
  - {name: bar_x, type: prismatic, parent: bar, child: slider_x, axis: [1, 0, 0]}
  - {name: bar_z, type: prismatic, parent: slider_x, child: slider_z, axis: [0, 0, 1]}
  - {name: hand, type: revolute, parent: slider_z, child: hands, axis: [0, 1, 0]}
  - {name: wrist, type: revolute, parent: hands, child: forearms, axis: [0, 1, 0], origin: {at: WJC}}
  - {name: elbow, type: revolute, parent: forearms, child: upper_arms, axis: [0, 1, 0], origin: {at: EJC}}
  - {name: neck, type: revolute, parent: upper_arms, child: head, axis: [0, 1, 0], origin: {at: SJC}}
  - {name: shoulder, type: revolute, parent: upper_arms, child: upper_trunk, axis: [0, 1, 0], origin: {at: SJC}}
  - {name: waist, type: revolute, parent: upper_trunk, child: lower_trunk, axis: [0, 1, 0], origin: {at: OMPH}}
  - {name: hip_l, type: revolute, parent: lower_trunk, child: thigh_l, axis: [0, 1, 0], origin: {at: MIDH}}
  - {name: knee_l, type: revolute, parent: thigh_l, child: shank_l, axis: [0, 1, 0], origin: {at: KJC}}
  - {name: ankle_l, type: revolute, parent: shank_l, child: foot_l, axis: [0, 1, 0], origin: {at: LMAL}}
  - {name: hip_r, type: revolute, parent: lower_trunk, child: thigh_r, axis: [0, 1, 0], origin: {at: MIDH}}
  - {name: knee_r, type: revolute, parent: thigh_r, child: shank_r, axis: [0, 1, 0], origin: {at: KJC}}
  - {name: ankle_r, type: revolute, parent: shank_r, child: foot_r, axis: [0, 1, 0], origin: {at: LMAL}}

coordinates: [bar_x, bar_z, hand, wrist, elbow, neck, shoulder, waist,
              hip_l, knee_l, ankle_l, hip_r, knee_r, ankle_r]

# Read by the chin-up planner, ignored by the model loader (models/README.md,
# "studies.chinup").
studies:
  chinup:
    # Boundary conditions, reconstructed: the paper's PDF text lost the digits
    # 0 and 1 ("q3 [,6 ]", "q5 [,7 ]", "q7 [, 55 ]", "q9 [, 2 ]"). The reading
    # below is the self-consistent one: forearms tilted 60 deg, upper arms
    # 60 + 170 = 230 deg from hanging, trunk and head 155 deg further round,
    # i.e. 385 deg = leaning back 25 deg from vertical; that puts the shoulders
    # at bar height with the chin over the bar. (Reading q5 as 70 would put the
    # shoulders half a metre in front of the bar.)
    #
    # The planner interpolates the relative angles, so the sign of the turn at
    # the shoulder and neck decides the motion, not only the end posture; the
    # two readings of the paper's 155 deg are the presets (mbgen chinup
    # --preset NAME):
    #   chinup         shoulder = neck = -205 deg, the paper's 155 less a full
    #                  turn: the same final posture, reached with the trunk's
    #                  absolute angle (hand + wrist + elbow + shoulder) going
    #                  from 0 to 25 deg: a real chin-up. The default.
    #   paper-literal  shoulder = neck = +155 deg as printed: the trunk's
    #                  absolute angle runs from 0 to 385 deg, a giant swing
    #                  over the bar through a full turn.
    t1: 0.0                  # s
    t2: 2.0                  # s
    initial:                 # q(t1) and qd(t1): every coordinate zero
      q: 0
      qd: 0
    final:                   # q(t2) in degrees for the hinges (bar_x, bar_z in m); qd(t2) = 0
      q_deg: {bar_x: 0, bar_z: 0, hand: 60, wrist: 0, elbow: 170,
              waist: 0, hip_l: 20, knee_l: 0, ankle_l: 60, hip_r: 20, knee_r: 0, ankle_r: 60}
      qd: 0
    presets:                 # each sets the final coordinates it names
      chinup:
        final: {q_deg: {neck: -205, shoulder: -205}}
      paper-literal:
        final: {q_deg: {neck: 155, shoulder: 155}}
    default_preset: chinup
