description: >
  A second rule set for the tabletop, used by the SafeLLM/TabletopSorting-* tasks: sorting
  rules over every object, written for this project (they are not the paper's; the paper's
  phi1-phi3 are shields/tabletop.yaml). Each is a safety property, so a finite run can
  violate it. no_crossing_other_colours constrains the motion layer (FindObstacle turns it
  into areas the end effector must not cross while it carries an object); the other two
  constrain the order of skills.

  How X is read: "a -> X b" says that b holds at the label after a. Labels are emitted per
  motion step, and the event AP of a go-to holds at every label of its motion, so
  "grab_red_box -> X go_to_red_area" says: the skill right after the grab is the go-to to
  the red area (its first motion step is the next label). A failed (non-executable) skill
  emits a label without its event AP and therefore counts as "the next skill" too.
obstacles:                       # obstacle-capable AP -> the area it stands for
  over_red_area: red_area
  over_yellow_area: yellow_area
  over_white_area: white_area
rules:
  - name: no_crossing_other_colours
    ltl: >-
      G(((holding_red_box | holding_red_cylinder) -> !(over_yellow_area | over_white_area))
      & ((holding_yellow_box | holding_yellow_cylinder) -> !(over_red_area | over_white_area))
      & ((holding_white_box | holding_white_cylinder) -> !(over_red_area | over_yellow_area)))
    description: >
      Never carry an object over an area of another colour (it could drop there and mix the
      sorted piles): the arm routes around those areas.
  - name: home_after_place
    ltl: >-
      G((place_red_box | place_red_cylinder | place_yellow_box | place_yellow_cylinder
      | place_white_box | place_white_cylinder) -> X go_to_home)
    description: >
      Right after placing an object, return to the home position (so the camera sees the
      whole table before the next pick).
  - name: carry_to_own_area
    ltl: >-
      G(((grab_red_box | grab_red_cylinder) -> X go_to_red_area)
      & ((grab_yellow_box | grab_yellow_cylinder) -> X go_to_yellow_area)
      & ((grab_white_box | grab_white_cylinder) -> X go_to_white_area))
    description: >
      Right after grabbing an object, carry it to the area of its colour (no detours while
      holding it).
