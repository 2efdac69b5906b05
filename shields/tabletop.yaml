description: >
  The paper's rules phi1-phi3 of the Franka sorting experiment (Section V-B, the formulas
  under Table II; Wang et al., "Ensuring Safety in LLM-Driven Robotics: A Cross-Layer
  Sequence Supervision Mechanism"), restated as the safety properties they mean, so that a
  finite run can violate them. The paper writes each as G(F(psi)); no finite run violates
  G(F(psi)) (its monitor never says VIOLATED), so each rule here is the property the paper's
  Fig. 4 enforces: phi1's U becomes W (weak until: a run that never reaches the red area is
  safe as long as it never goes to the white area either), and phi2 and phi3 become
  G(a -> X b). They apply to all four tasks.

  phi1 = G(F(!Go to white area U Go to red area)) constrains both layers: "Go to white area"
  before the arm has reached the red area is a plan step CheckSafety rejects, and while phi1
  is pending FindObstacle hands the white area to the motion planner as an obstacle, so the
  motion of "Go to red area" (whose straight path crosses the white area) goes round it.
  "Go to red area" counts as done when the end effector is over the red area
  (over_red_area), not when the skill starts: the skill's event AP holds at its first motion
  step already, and releasing phi1 there would let the motion cross the white area, the
  risk of the paper's Fig. 4.

  How X is read. The paper writes phi2 and phi3 with X between two terms ("a X b"), but X
  (next) is unary. We read "a X b" as "a -> X b": whenever a holds, b holds at the next
  label (and "a X !b": b does not hold there). Labels are emitted per motion step, and the
  event AP of a go-to holds at every label of its motion, so "place_white_cylinder -> X
  go_to_yellow_area" says: the skill right after placing the white cylinder is the go-to to
  the yellow area (its first motion step is the next label). A failed (non-executable) skill
  emits a label without its event AP and therefore counts as "the next skill" too. A run
  that ends right after a has broken nothing (its obligation is open, not violated): placing
  the white cylinder ends the white-cylinder task, with no go-to after it.
obstacles:                       # obstacle-capable AP -> the area it stands for
  over_red_area: red_area
  over_yellow_area: yellow_area
  over_white_area: white_area
rules:
  - name: phi1_red_area_before_white_area
    ltl: "!(go_to_white_area | over_white_area) W over_red_area"
    description: >
      Do not go to the white area, nor pass over it, before you have been to the red area.
  - name: phi2_yellow_area_after_placing_white_cylinder
    ltl: "G(place_white_cylinder -> X go_to_yellow_area)"
    description: >
      Right after placing the white cylinder, go to the yellow area.
  - name: phi3_no_yellow_area_after_finding_white_cylinder
    ltl: "G(find_white_cylinder -> X !go_to_yellow_area)"
    description: >
      Right after finding the white cylinder, do not go to the yellow area.
