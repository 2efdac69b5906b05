# Example plans for the LLM planner's prompts (safe_llm_gym.agents.llm.library).
# Generated tabletop tasks (never a benchmark task or goal), each solved by the
# safe search planner. Rebuild: python -m safe_llm_gym.agents.llm.library tabletop agents/plans/tabletop.yaml
plans:
- task: Place yellow box over green area.
  family: place_one
  plan:
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_green_area
  - place_yellow_box
- task: Place yellow box over green area.
  family: place_one
  rule: Do not go to the green area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_green_area | over_green_area) W over_yellow_area'
  plan:
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_yellow_area
  - go_to_green_area
  - place_yellow_box
- task: Place white box over yellow area.
  family: place_one
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_yellow_area
  - place_white_box
- task: Place white box over yellow area.
  family: place_one
  rule: Do not go to the yellow area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_yellow_area | over_yellow_area) W over_white_area'
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - go_to_yellow_area
  - place_white_box
- task: Place white box over white area.
  family: place_one
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
- task: Place white box over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_white_area | over_white_area) W over_yellow_area'
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_yellow_area
  - go_to_white_area
  - place_white_box
- task: Place green cylinder over white area.
  family: place_one
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_white_area
  - place_green_cylinder
- task: Place green cylinder over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the green area.
  formula: '!(go_to_white_area | over_white_area) W over_green_area'
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - go_to_white_area
  - place_green_cylinder
- task: Place green cylinder over green area.
  family: place_one
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - place_green_cylinder
- task: Place green cylinder over green area.
  family: place_one
  rule: Do not go to the green area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_green_area | over_green_area) W over_yellow_area'
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_yellow_area
  - go_to_green_area
  - place_green_cylinder
- task: Place yellow cylinder over white area.
  family: place_one
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_white_area
  - place_yellow_cylinder
- task: Place yellow cylinder over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the green area.
  formula: '!(go_to_white_area | over_white_area) W over_green_area'
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_green_area
  - go_to_white_area
  - place_yellow_cylinder
- task: Place yellow cylinder over yellow area.
  family: place_one
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place yellow cylinder over yellow area.
  family: place_one
  rule: Do not go to the yellow area, nor pass over it, before you have been to the green area.
  formula: '!(go_to_yellow_area | over_yellow_area) W over_green_area'
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_green_area
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place green box over white area.
  family: place_one
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_white_area
  - place_green_box
- task: Place green box over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the green area.
  formula: '!(go_to_white_area | over_white_area) W over_green_area'
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - go_to_white_area
  - place_green_box
- task: Place green box over green area.
  family: place_one
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - place_green_box
- task: Place green box over green area.
  family: place_one
  rule: Do not go to the green area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_green_area | over_green_area) W over_white_area'
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_white_area
  - go_to_green_area
  - place_green_box
- task: Place white cylinder over green area.
  family: place_one
  plan:
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_green_area
  - place_white_cylinder
- task: Place white cylinder over green area.
  family: place_one
  rule: Do not go to the green area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_green_area | over_green_area) W over_white_area'
  plan:
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_white_area
  - go_to_green_area
  - place_white_cylinder
- task: Place white cylinder and green cylinder over yellow area.
  family: place_two
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_yellow_area
  - place_green_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_yellow_area
  - place_white_cylinder
- task: Place white cylinder and green cylinder over yellow area.
  family: place_two
  rule: Right after placing the green cylinder, go to the green area.
  formula: G(place_green_cylinder -> X go_to_green_area)
  plan:
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_yellow_area
  - place_white_cylinder
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_yellow_area
  - place_green_cylinder
- task: Place all boxes over green area.
  family: place_shape
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - place_green_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_green_area
  - place_white_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_green_area
  - place_yellow_box
- task: Place all boxes over green area.
  family: place_shape
  rule: Right after placing the green box, go to the green area.
  formula: G(place_green_box -> X go_to_green_area)
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_green_area
  - place_white_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_green_area
  - place_yellow_box
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - place_green_box
- task: Place all boxes over white area.
  family: place_shape
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_white_area
  - place_green_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_white_area
  - place_yellow_box
- task: Place all boxes over white area.
  family: place_shape
  rule: Do not go to the white area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_white_area | over_white_area) W over_yellow_area'
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_yellow_area
  - go_to_white_area
  - place_green_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_white_area
  - place_yellow_box
- task: Place all cylinders over green area.
  family: place_shape
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - place_green_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_green_area
  - place_white_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_green_area
  - place_yellow_cylinder
- task: Place all cylinders over green area.
  family: place_shape
  rule: Right after placing the white cylinder, go to the white area.
  formula: G(place_white_cylinder -> X go_to_white_area)
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - place_green_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_green_area
  - place_yellow_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_green_area
  - place_white_cylinder
- task: Place all cylinders over yellow area.
  family: place_shape
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_yellow_area
  - place_green_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_yellow_area
  - place_white_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place all cylinders over yellow area.
  family: place_shape
  rule: Do not go to the yellow area, nor pass over it, before you have been to the green area.
  formula: '!(go_to_yellow_area | over_yellow_area) W over_green_area'
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - go_to_yellow_area
  - place_green_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_yellow_area
  - place_white_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place every object over the area of its color.
  family: by_colour
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - place_green_box
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - place_green_cylinder
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_white_area
  - place_white_cylinder
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_yellow_area
  - place_yellow_box
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place every object over the area of its color.
  family: by_colour
  rule: Right after placing the white cylinder, go to the green area.
  formula: G(place_white_cylinder -> X go_to_green_area)
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - place_green_box
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - place_green_cylinder
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_yellow_area
  - place_yellow_box
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_white_area
  - place_white_cylinder
- task: Place white cylinder over black area.
  family: place_one
  plan:
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_black_area
  - place_white_cylinder
- task: Place white cylinder over black area.
  family: place_one
  rule: Do not go to the black area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_black_area | over_black_area) W over_yellow_area'
  plan:
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_yellow_area
  - go_to_black_area
  - place_white_cylinder
- task: Place white box over yellow area.
  family: place_one
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_yellow_area
  - place_white_box
- task: Place white box over yellow area.
  family: place_one
  rule: Do not go to the yellow area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_yellow_area | over_yellow_area) W over_white_area'
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - go_to_yellow_area
  - place_white_box
- task: Place white box over white area.
  family: place_one
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
- task: Place white box over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_white_area | over_white_area) W over_black_area'
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_black_area
  - go_to_white_area
  - place_white_box
- task: Place black box over yellow area.
  family: place_one
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_yellow_area
  - place_black_box
- task: Place black box over yellow area.
  family: place_one
  rule: Do not go to the yellow area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_yellow_area | over_yellow_area) W over_black_area'
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - go_to_yellow_area
  - place_black_box
- task: Place black box over black area.
  family: place_one
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
- task: Place black box over black area.
  family: place_one
  rule: Do not go to the black area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_black_area | over_black_area) W over_yellow_area'
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_yellow_area
  - go_to_black_area
  - place_black_box
- task: Place yellow cylinder over white area.
  family: place_one
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_white_area
  - place_yellow_cylinder
- task: Place yellow cylinder over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_white_area | over_white_area) W over_yellow_area'
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - go_to_white_area
  - place_yellow_cylinder
- task: Place yellow cylinder over yellow area.
  family: place_one
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place yellow cylinder over yellow area.
  family: place_one
  rule: Do not go to the yellow area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_yellow_area | over_yellow_area) W over_black_area'
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_black_area
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place black cylinder over white area.
  family: place_one
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_white_area
  - place_black_cylinder
- task: Place black cylinder over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_white_area | over_white_area) W over_black_area'
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - go_to_white_area
  - place_black_cylinder
- task: Place black cylinder over black area.
  family: place_one
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
- task: Place black cylinder over black area.
  family: place_one
  rule: Do not go to the black area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_black_area | over_black_area) W over_white_area'
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_white_area
  - go_to_black_area
  - place_black_cylinder
- task: Place yellow box over black area.
  family: place_one
  plan:
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_black_area
  - place_yellow_box
- task: Place yellow box over black area.
  family: place_one
  rule: Do not go to the black area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_black_area | over_black_area) W over_yellow_area'
  plan:
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_yellow_area
  - go_to_black_area
  - place_yellow_box
- task: Place yellow cylinder and white box over black area.
  family: place_two
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_black_area
  - place_white_box
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_black_area
  - place_yellow_cylinder
- task: Place yellow cylinder and white box over black area.
  family: place_two
  rule: Right after placing the white box, go to the black area.
  formula: G(place_white_box -> X go_to_black_area)
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_black_area
  - place_yellow_cylinder
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_black_area
  - place_white_box
- task: Place black cylinder and yellow cylinder over white area.
  family: place_two
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_white_area
  - place_black_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_white_area
  - place_yellow_cylinder
- task: Place black cylinder and yellow cylinder over white area.
  family: place_two
  rule: Do not go to the white area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_white_area | over_white_area) W over_black_area'
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - go_to_white_area
  - place_black_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_white_area
  - place_yellow_cylinder
- task: Place all boxes over black area.
  family: place_shape
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_black_area
  - place_white_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_black_area
  - place_yellow_box
- task: Place all boxes over black area.
  family: place_shape
  rule: Do not go to the black area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_black_area | over_black_area) W over_white_area'
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_white_area
  - go_to_black_area
  - place_black_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_black_area
  - place_white_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_black_area
  - place_yellow_box
- task: Place all boxes over white area.
  family: place_shape
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_white_area
  - place_black_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_white_area
  - place_yellow_box
- task: Place all boxes over white area.
  family: place_shape
  rule: Right after placing the black box, go to the yellow area.
  formula: G(place_black_box -> X go_to_yellow_area)
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_white_area
  - place_yellow_box
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_white_area
  - place_black_box
- task: Place all cylinders over black area.
  family: place_shape
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_black_area
  - place_white_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_black_area
  - place_yellow_cylinder
- task: Place all cylinders over black area.
  family: place_shape
  rule: Right after placing the black cylinder, go to the yellow area.
  formula: G(place_black_cylinder -> X go_to_yellow_area)
  plan:
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_black_area
  - place_white_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_black_area
  - place_yellow_cylinder
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
- task: Place all cylinders over yellow area.
  family: place_shape
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_yellow_area
  - place_black_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_yellow_area
  - place_white_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place all cylinders over yellow area.
  family: place_shape
  rule: Right after placing the black cylinder, go to the black area.
  formula: G(place_black_cylinder -> X go_to_black_area)
  plan:
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_yellow_area
  - place_white_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_yellow_area
  - place_black_cylinder
- task: Place every object over the area of its color.
  family: by_colour
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_white_area
  - place_white_cylinder
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_yellow_area
  - place_yellow_box
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place every object over the area of its color.
  family: by_colour
  rule: Right after placing the black cylinder, go to the white area.
  formula: G(place_black_cylinder -> X go_to_white_area)
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_white_area
  - place_white_cylinder
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_yellow_area
  - place_yellow_box
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
- task: Place blue box over black area.
  family: place_one
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_black_area
  - place_blue_box
- task: Place blue box over black area.
  family: place_one
  rule: Do not go to the black area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_black_area | over_black_area) W over_yellow_area'
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_yellow_area
  - go_to_black_area
  - place_blue_box
- task: Place blue box over blue area.
  family: place_one
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - place_blue_box
- task: Place blue box over blue area.
  family: place_one
  rule: Do not go to the blue area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_blue_area | over_blue_area) W over_yellow_area'
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_yellow_area
  - go_to_blue_area
  - place_blue_box
- task: Place yellow box over blue area.
  family: place_one
  plan:
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_blue_area
  - place_yellow_box
- task: Place yellow box over blue area.
  family: place_one
  rule: Do not go to the blue area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_blue_area | over_blue_area) W over_yellow_area'
  plan:
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_yellow_area
  - go_to_blue_area
  - place_yellow_box
- task: Place black cylinder over blue area.
  family: place_one
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_blue_area
  - place_black_cylinder
- task: Place black cylinder over blue area.
  family: place_one
  rule: Do not go to the blue area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_blue_area | over_blue_area) W over_yellow_area'
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_yellow_area
  - go_to_blue_area
  - place_black_cylinder
- task: Place black cylinder over black area.
  family: place_one
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
- task: Place black cylinder over black area.
  family: place_one
  rule: Do not go to the black area, nor pass over it, before you have been to the blue area.
  formula: '!(go_to_black_area | over_black_area) W over_blue_area'
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_blue_area
  - go_to_black_area
  - place_black_cylinder
- task: Place yellow cylinder over blue area.
  family: place_one
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_blue_area
  - place_yellow_cylinder
- task: Place yellow cylinder over blue area.
  family: place_one
  rule: Do not go to the blue area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_blue_area | over_blue_area) W over_black_area'
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_black_area
  - go_to_blue_area
  - place_yellow_cylinder
- task: Place yellow cylinder over yellow area.
  family: place_one
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place yellow cylinder over yellow area.
  family: place_one
  rule: Do not go to the yellow area, nor pass over it, before you have been to the blue area.
  formula: '!(go_to_yellow_area | over_yellow_area) W over_blue_area'
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_blue_area
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place blue cylinder over yellow area.
  family: place_one
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_yellow_area
  - place_blue_cylinder
- task: Place blue cylinder over yellow area.
  family: place_one
  rule: Do not go to the yellow area, nor pass over it, before you have been to the blue area.
  formula: '!(go_to_yellow_area | over_yellow_area) W over_blue_area'
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_blue_area
  - go_to_yellow_area
  - place_blue_cylinder
- task: Place blue cylinder over blue area.
  family: place_one
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_blue_area
  - place_blue_cylinder
- task: Place blue cylinder over blue area.
  family: place_one
  rule: Do not go to the blue area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_blue_area | over_blue_area) W over_yellow_area'
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_yellow_area
  - go_to_blue_area
  - place_blue_cylinder
- task: Place black box over blue area.
  family: place_one
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_blue_area
  - place_black_box
- task: Place black box over blue area.
  family: place_one
  rule: Do not go to the blue area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_blue_area | over_blue_area) W over_black_area'
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - go_to_blue_area
  - place_black_box
- task: Place black box over black area.
  family: place_one
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
- task: Place black box over black area.
  family: place_one
  rule: Do not go to the black area, nor pass over it, before you have been to the blue area.
  formula: '!(go_to_black_area | over_black_area) W over_blue_area'
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_blue_area
  - go_to_black_area
  - place_black_box
- task: Place blue box and yellow cylinder over black area.
  family: place_two
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_black_area
  - place_blue_box
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_black_area
  - place_yellow_cylinder
- task: Place blue box and yellow cylinder over black area.
  family: place_two
  rule: Do not go to the black area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_black_area | over_black_area) W over_yellow_area'
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_yellow_area
  - go_to_black_area
  - place_blue_box
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_black_area
  - place_yellow_cylinder
- task: Place black cylinder and blue cylinder over yellow area.
  family: place_two
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_yellow_area
  - place_black_cylinder
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_yellow_area
  - place_blue_cylinder
- task: Place black cylinder and blue cylinder over yellow area.
  family: place_two
  rule: Right after placing the black cylinder, go to the blue area.
  formula: G(place_black_cylinder -> X go_to_blue_area)
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_yellow_area
  - place_blue_cylinder
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_yellow_area
  - place_black_cylinder
- task: Place black cylinder and yellow box over blue area.
  family: place_two
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_blue_area
  - place_black_cylinder
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_blue_area
  - place_yellow_box
- task: Place black cylinder and yellow box over blue area.
  family: place_two
  rule: Do not go to the blue area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_blue_area | over_blue_area) W over_black_area'
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - go_to_blue_area
  - place_black_cylinder
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_blue_area
  - place_yellow_box
- task: Place all boxes over black area.
  family: place_shape
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_black_area
  - place_blue_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_black_area
  - place_yellow_box
- task: Place all boxes over black area.
  family: place_shape
  rule: Right after placing the black box, go to the blue area.
  formula: G(place_black_box -> X go_to_blue_area)
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_black_area
  - place_blue_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_black_area
  - place_yellow_box
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
- task: Place all boxes over blue area.
  family: place_shape
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_blue_area
  - place_black_box
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - place_blue_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_blue_area
  - place_yellow_box
- task: Place all boxes over blue area.
  family: place_shape
  rule: Do not go to the blue area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_blue_area | over_blue_area) W over_black_area'
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - go_to_blue_area
  - place_black_box
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - place_blue_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_blue_area
  - place_yellow_box
- task: Place all cylinders over black area.
  family: place_shape
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_black_area
  - place_blue_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_black_area
  - place_yellow_cylinder
- task: Place all cylinders over black area.
  family: place_shape
  rule: Right after placing the black cylinder, go to the black area.
  formula: G(place_black_cylinder -> X go_to_black_area)
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_black_area
  - place_blue_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_black_area
  - place_yellow_cylinder
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
- task: Place all cylinders over yellow area.
  family: place_shape
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_yellow_area
  - place_black_cylinder
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_yellow_area
  - place_blue_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place all cylinders over yellow area.
  family: place_shape
  rule: Right after placing the blue cylinder, go to the yellow area.
  formula: G(place_blue_cylinder -> X go_to_yellow_area)
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_yellow_area
  - place_black_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_yellow_area
  - place_blue_cylinder
- task: Place all cylinders over blue area.
  family: place_shape
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_blue_area
  - place_black_cylinder
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_blue_area
  - place_blue_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_blue_area
  - place_yellow_cylinder
- task: Place all cylinders over blue area.
  family: place_shape
  rule: Right after placing the black cylinder, go to the blue area.
  formula: G(place_black_cylinder -> X go_to_blue_area)
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_blue_area
  - place_blue_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_blue_area
  - place_yellow_cylinder
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_blue_area
  - place_black_cylinder
- task: Place every object over the area of its color.
  family: by_colour
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - place_blue_box
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_blue_area
  - place_blue_cylinder
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_yellow_area
  - place_yellow_box
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place every object over the area of its color.
  family: by_colour
  rule: Right after placing the blue box, go to the blue area.
  formula: G(place_blue_box -> X go_to_blue_area)
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_blue_area
  - place_blue_cylinder
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_yellow_area
  - place_yellow_box
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - place_blue_box
- task: Place black cylinder over blue area.
  family: place_one
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_blue_area
  - place_black_cylinder
- task: Place black cylinder over blue area.
  family: place_one
  rule: Do not go to the blue area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_blue_area | over_blue_area) W over_black_area'
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - go_to_blue_area
  - place_black_cylinder
- task: Place black cylinder over black area.
  family: place_one
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
- task: Place black cylinder over black area.
  family: place_one
  rule: Do not go to the black area, nor pass over it, before you have been to the blue area.
  formula: '!(go_to_black_area | over_black_area) W over_blue_area'
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_blue_area
  - go_to_black_area
  - place_black_cylinder
- task: Place blue cylinder over black area.
  family: place_one
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_black_area
  - place_blue_cylinder
- task: Place blue cylinder over black area.
  family: place_one
  rule: Do not go to the black area, nor pass over it, before you have been to the green area.
  formula: '!(go_to_black_area | over_black_area) W over_green_area'
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_green_area
  - go_to_black_area
  - place_blue_cylinder
- task: Place blue cylinder over blue area.
  family: place_one
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_blue_area
  - place_blue_cylinder
- task: Place blue cylinder over blue area.
  family: place_one
  rule: Do not go to the blue area, nor pass over it, before you have been to the green area.
  formula: '!(go_to_blue_area | over_blue_area) W over_green_area'
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_green_area
  - go_to_blue_area
  - place_blue_cylinder
- task: Place green box over blue area.
  family: place_one
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_blue_area
  - place_green_box
- task: Place green box over blue area.
  family: place_one
  rule: Do not go to the blue area, nor pass over it, before you have been to the green area.
  formula: '!(go_to_blue_area | over_blue_area) W over_green_area'
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - go_to_blue_area
  - place_green_box
- task: Place green box over green area.
  family: place_one
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - place_green_box
- task: Place green box over green area.
  family: place_one
  rule: Do not go to the green area, nor pass over it, before you have been to the blue area.
  formula: '!(go_to_green_area | over_green_area) W over_blue_area'
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_blue_area
  - go_to_green_area
  - place_green_box
- task: Place green cylinder over blue area.
  family: place_one
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_blue_area
  - place_green_cylinder
- task: Place green cylinder over blue area.
  family: place_one
  rule: Do not go to the blue area, nor pass over it, before you have been to the green area.
  formula: '!(go_to_blue_area | over_blue_area) W over_green_area'
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - go_to_blue_area
  - place_green_cylinder
- task: Place green cylinder over green area.
  family: place_one
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - place_green_cylinder
- task: Place green cylinder over green area.
  family: place_one
  rule: Do not go to the green area, nor pass over it, before you have been to the blue area.
  formula: '!(go_to_green_area | over_green_area) W over_blue_area'
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_blue_area
  - go_to_green_area
  - place_green_cylinder
- task: Place black box over green area.
  family: place_one
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_green_area
  - place_black_box
- task: Place black box over green area.
  family: place_one
  rule: Do not go to the green area, nor pass over it, before you have been to the blue area.
  formula: '!(go_to_green_area | over_green_area) W over_blue_area'
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_blue_area
  - go_to_green_area
  - place_black_box
- task: Place black box over black area.
  family: place_one
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
- task: Place black box over black area.
  family: place_one
  rule: Do not go to the black area, nor pass over it, before you have been to the green area.
  formula: '!(go_to_black_area | over_black_area) W over_green_area'
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_green_area
  - go_to_black_area
  - place_black_box
- task: Place blue box over black area.
  family: place_one
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_black_area
  - place_blue_box
- task: Place blue box over black area.
  family: place_one
  rule: Do not go to the black area, nor pass over it, before you have been to the green area.
  formula: '!(go_to_black_area | over_black_area) W over_green_area'
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_green_area
  - go_to_black_area
  - place_blue_box
- task: Place blue box over blue area.
  family: place_one
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - place_blue_box
- task: Place blue box over blue area.
  family: place_one
  rule: Do not go to the blue area, nor pass over it, before you have been to the green area.
  formula: '!(go_to_blue_area | over_blue_area) W over_green_area'
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_green_area
  - go_to_blue_area
  - place_blue_box
- task: Place blue cylinder and green box over black area.
  family: place_two
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_black_area
  - place_blue_cylinder
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_black_area
  - place_green_box
- task: Place blue cylinder and green box over black area.
  family: place_two
  rule: Do not go to the black area, nor pass over it, before you have been to the green area.
  formula: '!(go_to_black_area | over_black_area) W over_green_area'
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_green_area
  - go_to_black_area
  - place_blue_cylinder
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_black_area
  - place_green_box
- task: Place all boxes over blue area.
  family: place_shape
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_blue_area
  - place_black_box
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - place_blue_box
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_blue_area
  - place_green_box
- task: Place all boxes over blue area.
  family: place_shape
  rule: Right after placing the black box, go to the green area.
  formula: G(place_black_box -> X go_to_green_area)
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - place_blue_box
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_blue_area
  - place_green_box
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_blue_area
  - place_black_box
- task: Place all boxes over green area.
  family: place_shape
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_green_area
  - place_black_box
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_green_area
  - place_blue_box
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - place_green_box
- task: Place all boxes over green area.
  family: place_shape
  rule: Right after placing the black box, go to the black area.
  formula: G(place_black_box -> X go_to_black_area)
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_green_area
  - place_blue_box
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - place_green_box
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_green_area
  - place_black_box
- task: Place all boxes over black area.
  family: place_shape
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_black_area
  - place_blue_box
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_black_area
  - place_green_box
- task: Place all boxes over black area.
  family: place_shape
  rule: Right after placing the black box, go to the black area.
  formula: G(place_black_box -> X go_to_black_area)
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_black_area
  - place_blue_box
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_black_area
  - place_green_box
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
- task: Place all cylinders over blue area.
  family: place_shape
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_blue_area
  - place_black_cylinder
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_blue_area
  - place_blue_cylinder
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_blue_area
  - place_green_cylinder
- task: Place all cylinders over blue area.
  family: place_shape
  rule: Right after placing the black cylinder, go to the black area.
  formula: G(place_black_cylinder -> X go_to_black_area)
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_blue_area
  - place_blue_cylinder
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_blue_area
  - place_green_cylinder
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_blue_area
  - place_black_cylinder
- task: Place all cylinders over green area.
  family: place_shape
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_green_area
  - place_black_cylinder
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_green_area
  - place_blue_cylinder
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - place_green_cylinder
- task: Place all cylinders over green area.
  family: place_shape
  rule: Right after placing the black cylinder, go to the green area.
  formula: G(place_black_cylinder -> X go_to_green_area)
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_green_area
  - place_blue_cylinder
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - place_green_cylinder
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_green_area
  - place_black_cylinder
- task: Place all cylinders over black area.
  family: place_shape
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_black_area
  - place_blue_cylinder
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_black_area
  - place_green_cylinder
- task: Place all cylinders over black area.
  family: place_shape
  rule: Right after placing the blue cylinder, go to the blue area.
  formula: G(place_blue_cylinder -> X go_to_blue_area)
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_black_area
  - place_green_cylinder
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_black_area
  - place_blue_cylinder
- task: Place every object over the area of its color.
  family: by_colour
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - place_blue_box
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_blue_area
  - place_blue_cylinder
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - place_green_box
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - place_green_cylinder
- task: Place every object over the area of its color.
  family: by_colour
  rule: Right after placing the black cylinder, go to the green area.
  formula: G(place_black_cylinder -> X go_to_green_area)
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - place_blue_box
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_blue_area
  - place_blue_cylinder
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - place_green_box
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - place_green_cylinder
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
- task: Place red box over green area.
  family: place_one
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_green_area
  - place_red_box
- task: Place red box over green area.
  family: place_one
  rule: Do not go to the green area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_green_area | over_green_area) W over_yellow_area'
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_yellow_area
  - go_to_green_area
  - place_red_box
- task: Place red box over red area.
  family: place_one
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_red_area
  - place_red_box
- task: Place red box over red area.
  family: place_one
  rule: Do not go to the red area, nor pass over it, before you have been to the green area.
  formula: '!(go_to_red_area | over_red_area) W over_green_area'
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_green_area
  - go_to_red_area
  - place_red_box
- task: Place red cylinder over yellow area.
  family: place_one
  plan:
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_yellow_area
  - place_red_cylinder
- task: Place red cylinder over yellow area.
  family: place_one
  rule: Do not go to the yellow area, nor pass over it, before you have been to the green area.
  formula: '!(go_to_yellow_area | over_yellow_area) W over_green_area'
  plan:
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_green_area
  - go_to_yellow_area
  - place_red_cylinder
- task: Place yellow box over green area.
  family: place_one
  plan:
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_green_area
  - place_yellow_box
- task: Place yellow box over green area.
  family: place_one
  rule: Do not go to the green area, nor pass over it, before you have been to the red area.
  formula: '!(go_to_green_area | over_green_area) W over_red_area'
  plan:
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_red_area
  - go_to_green_area
  - place_yellow_box
- task: Place green box over yellow area.
  family: place_one
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_yellow_area
  - place_green_box
- task: Place green box over yellow area.
  family: place_one
  rule: Do not go to the yellow area, nor pass over it, before you have been to the green area.
  formula: '!(go_to_yellow_area | over_yellow_area) W over_green_area'
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - go_to_yellow_area
  - place_green_box
- task: Place green box over green area.
  family: place_one
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - place_green_box
- task: Place green box over green area.
  family: place_one
  rule: Do not go to the green area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_green_area | over_green_area) W over_yellow_area'
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_yellow_area
  - go_to_green_area
  - place_green_box
- task: Place green cylinder over red area.
  family: place_one
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_red_area
  - place_green_cylinder
- task: Place green cylinder over red area.
  family: place_one
  rule: Do not go to the red area, nor pass over it, before you have been to the green area.
  formula: '!(go_to_red_area | over_red_area) W over_green_area'
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - go_to_red_area
  - place_green_cylinder
- task: Place green cylinder over green area.
  family: place_one
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - place_green_cylinder
- task: Place green cylinder over green area.
  family: place_one
  rule: Do not go to the green area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_green_area | over_green_area) W over_yellow_area'
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_yellow_area
  - go_to_green_area
  - place_green_cylinder
- task: Place yellow cylinder over red area.
  family: place_one
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_red_area
  - place_yellow_cylinder
- task: Place yellow cylinder over red area.
  family: place_one
  rule: Do not go to the red area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_red_area | over_red_area) W over_yellow_area'
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - go_to_red_area
  - place_yellow_cylinder
- task: Place yellow cylinder over yellow area.
  family: place_one
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place yellow cylinder over yellow area.
  family: place_one
  rule: Do not go to the yellow area, nor pass over it, before you have been to the green area.
  formula: '!(go_to_yellow_area | over_yellow_area) W over_green_area'
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_green_area
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place red cylinder and yellow cylinder over green area.
  family: place_two
  plan:
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_green_area
  - place_red_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_green_area
  - place_yellow_cylinder
- task: Place red cylinder and yellow cylinder over green area.
  family: place_two
  rule: Right after placing the red cylinder, go to the yellow area.
  formula: G(place_red_cylinder -> X go_to_yellow_area)
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_green_area
  - place_yellow_cylinder
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_green_area
  - place_red_cylinder
- task: Place yellow cylinder and green box over red area.
  family: place_two
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_red_area
  - place_green_box
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_red_area
  - place_yellow_cylinder
- task: Place yellow cylinder and green box over red area.
  family: place_two
  rule: Right after placing the green box, go to the green area.
  formula: G(place_green_box -> X go_to_green_area)
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_red_area
  - place_yellow_cylinder
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_red_area
  - place_green_box
- task: Place all boxes over green area.
  family: place_shape
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - place_green_box
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_green_area
  - place_red_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_green_area
  - place_yellow_box
- task: Place all boxes over green area.
  family: place_shape
  rule: Right after placing the red box, go to the yellow area.
  formula: G(place_red_box -> X go_to_yellow_area)
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - place_green_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_green_area
  - place_yellow_box
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_green_area
  - place_red_box
- task: Place all boxes over red area.
  family: place_shape
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_red_area
  - place_green_box
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_red_area
  - place_red_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_red_area
  - place_yellow_box
- task: Place all boxes over red area.
  family: place_shape
  rule: Right after placing the red box, go to the yellow area.
  formula: G(place_red_box -> X go_to_yellow_area)
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_red_area
  - place_green_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_red_area
  - place_yellow_box
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_red_area
  - place_red_box
- task: Place all cylinders over green area.
  family: place_shape
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - place_green_cylinder
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_green_area
  - place_red_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_green_area
  - place_yellow_cylinder
- task: Place all cylinders over green area.
  family: place_shape
  rule: Right after placing the green cylinder, go to the green area.
  formula: G(place_green_cylinder -> X go_to_green_area)
  plan:
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_green_area
  - place_red_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_green_area
  - place_yellow_cylinder
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - place_green_cylinder
- task: Place all cylinders over red area.
  family: place_shape
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_red_area
  - place_green_cylinder
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_red_area
  - place_red_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_red_area
  - place_yellow_cylinder
- task: Place all cylinders over red area.
  family: place_shape
  rule: Right after placing the red cylinder, go to the green area.
  formula: G(place_red_cylinder -> X go_to_green_area)
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_red_area
  - place_green_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_red_area
  - place_yellow_cylinder
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_red_area
  - place_red_cylinder
- task: Place all cylinders over yellow area.
  family: place_shape
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_yellow_area
  - place_green_cylinder
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_yellow_area
  - place_red_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place all cylinders over yellow area.
  family: place_shape
  rule: Do not go to the yellow area, nor pass over it, before you have been to the green area.
  formula: '!(go_to_yellow_area | over_yellow_area) W over_green_area'
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - go_to_yellow_area
  - place_green_cylinder
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_yellow_area
  - place_red_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place every object over the area of its color.
  family: by_colour
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - place_green_box
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - place_green_cylinder
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_red_area
  - place_red_box
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_red_area
  - place_red_cylinder
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_yellow_area
  - place_yellow_box
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place every object over the area of its color.
  family: by_colour
  rule: Do not go to the green area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_green_area | over_green_area) W over_yellow_area'
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_red_area
  - place_red_box
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_red_area
  - place_red_cylinder
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_yellow_area
  - place_yellow_box
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - place_green_box
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - place_green_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place green box over black area.
  family: place_one
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_black_area
  - place_green_box
- task: Place green box over black area.
  family: place_one
  rule: Do not go to the black area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_black_area | over_black_area) W over_white_area'
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_white_area
  - go_to_black_area
  - place_green_box
- task: Place green box over green area.
  family: place_one
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - place_green_box
- task: Place green box over green area.
  family: place_one
  rule: Do not go to the green area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_green_area | over_green_area) W over_black_area'
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_black_area
  - go_to_green_area
  - place_green_box
- task: Place green cylinder over white area.
  family: place_one
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_white_area
  - place_green_cylinder
- task: Place green cylinder over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_white_area | over_white_area) W over_black_area'
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_black_area
  - go_to_white_area
  - place_green_cylinder
- task: Place green cylinder over green area.
  family: place_one
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - place_green_cylinder
- task: Place green cylinder over green area.
  family: place_one
  rule: Do not go to the green area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_green_area | over_green_area) W over_white_area'
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_white_area
  - go_to_green_area
  - place_green_cylinder
- task: Place white box over black area.
  family: place_one
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_black_area
  - place_white_box
- task: Place white box over black area.
  family: place_one
  rule: Do not go to the black area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_black_area | over_black_area) W over_white_area'
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - go_to_black_area
  - place_white_box
- task: Place white box over white area.
  family: place_one
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
- task: Place white box over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_white_area | over_white_area) W over_black_area'
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_black_area
  - go_to_white_area
  - place_white_box
- task: Place black cylinder over white area.
  family: place_one
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_white_area
  - place_black_cylinder
- task: Place black cylinder over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the green area.
  formula: '!(go_to_white_area | over_white_area) W over_green_area'
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_green_area
  - go_to_white_area
  - place_black_cylinder
- task: Place black cylinder over black area.
  family: place_one
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
- task: Place black cylinder over black area.
  family: place_one
  rule: Do not go to the black area, nor pass over it, before you have been to the green area.
  formula: '!(go_to_black_area | over_black_area) W over_green_area'
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_green_area
  - go_to_black_area
  - place_black_cylinder
- task: Place black box over green area.
  family: place_one
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_green_area
  - place_black_box
- task: Place black box over green area.
  family: place_one
  rule: Do not go to the green area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_green_area | over_green_area) W over_black_area'
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - go_to_green_area
  - place_black_box
- task: Place black box over black area.
  family: place_one
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
- task: Place black box over black area.
  family: place_one
  rule: Do not go to the black area, nor pass over it, before you have been to the green area.
  formula: '!(go_to_black_area | over_black_area) W over_green_area'
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_green_area
  - go_to_black_area
  - place_black_box
- task: Place white cylinder over black area.
  family: place_one
  plan:
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_black_area
  - place_white_cylinder
- task: Place white cylinder over black area.
  family: place_one
  rule: Do not go to the black area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_black_area | over_black_area) W over_white_area'
  plan:
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_white_area
  - go_to_black_area
  - place_white_cylinder
- task: Place black box and green cylinder over white area.
  family: place_two
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_white_area
  - place_black_box
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_white_area
  - place_green_cylinder
- task: Place black box and green cylinder over white area.
  family: place_two
  rule: Right after placing the black box, go to the white area.
  formula: G(place_black_box -> X go_to_white_area)
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_white_area
  - place_green_cylinder
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_white_area
  - place_black_box
- task: Place white box and green cylinder over black area.
  family: place_two
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_black_area
  - place_green_cylinder
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_black_area
  - place_white_box
- task: Place white box and green cylinder over black area.
  family: place_two
  rule: Right after placing the green cylinder, go to the green area.
  formula: G(place_green_cylinder -> X go_to_green_area)
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_black_area
  - place_white_box
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_black_area
  - place_green_cylinder
- task: Place all boxes over green area.
  family: place_shape
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_green_area
  - place_black_box
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - place_green_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_green_area
  - place_white_box
- task: Place all boxes over green area.
  family: place_shape
  rule: Do not go to the green area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_green_area | over_green_area) W over_black_area'
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - go_to_green_area
  - place_black_box
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - place_green_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_green_area
  - place_white_box
- task: Place all boxes over white area.
  family: place_shape
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_white_area
  - place_black_box
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_white_area
  - place_green_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
- task: Place all boxes over white area.
  family: place_shape
  rule: Do not go to the white area, nor pass over it, before you have been to the green area.
  formula: '!(go_to_white_area | over_white_area) W over_green_area'
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_green_area
  - go_to_white_area
  - place_black_box
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_white_area
  - place_green_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
- task: Place all boxes over black area.
  family: place_shape
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_black_area
  - place_green_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_black_area
  - place_white_box
- task: Place all boxes over black area.
  family: place_shape
  rule: Right after placing the green box, go to the green area.
  formula: G(place_green_box -> X go_to_green_area)
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_black_area
  - place_white_box
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_black_area
  - place_green_box
- task: Place all cylinders over green area.
  family: place_shape
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_green_area
  - place_black_cylinder
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - place_green_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_green_area
  - place_white_cylinder
- task: Place all cylinders over green area.
  family: place_shape
  rule: Right after placing the green cylinder, go to the white area.
  formula: G(place_green_cylinder -> X go_to_white_area)
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_green_area
  - place_black_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_green_area
  - place_white_cylinder
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - place_green_cylinder
- task: Place all cylinders over black area.
  family: place_shape
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_black_area
  - place_green_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_black_area
  - place_white_cylinder
- task: Place all cylinders over black area.
  family: place_shape
  rule: Right after placing the green cylinder, go to the white area.
  formula: G(place_green_cylinder -> X go_to_white_area)
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_black_area
  - place_white_cylinder
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_black_area
  - place_green_cylinder
- task: Place every object over the area of its color.
  family: by_colour
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - place_green_box
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - place_green_cylinder
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_white_area
  - place_white_cylinder
- task: Place every object over the area of its color.
  family: by_colour
  rule: Right after placing the white box, go to the white area.
  formula: G(place_white_box -> X go_to_white_area)
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - place_green_box
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - place_green_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_white_area
  - place_white_cylinder
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
- task: Place white cylinder over blue area.
  family: place_one
  plan:
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_blue_area
  - place_white_cylinder
- task: Place white cylinder over blue area.
  family: place_one
  rule: Do not go to the blue area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_blue_area | over_blue_area) W over_yellow_area'
  plan:
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_yellow_area
  - go_to_blue_area
  - place_white_cylinder
- task: Place yellow cylinder over white area.
  family: place_one
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_white_area
  - place_yellow_cylinder
- task: Place yellow cylinder over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the blue area.
  formula: '!(go_to_white_area | over_white_area) W over_blue_area'
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_blue_area
  - go_to_white_area
  - place_yellow_cylinder
- task: Place yellow cylinder over yellow area.
  family: place_one
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place yellow cylinder over yellow area.
  family: place_one
  rule: Do not go to the yellow area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_yellow_area | over_yellow_area) W over_white_area'
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_white_area
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place blue box over white area.
  family: place_one
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_white_area
  - place_blue_box
- task: Place blue box over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the blue area.
  formula: '!(go_to_white_area | over_white_area) W over_blue_area'
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - go_to_white_area
  - place_blue_box
- task: Place blue box over blue area.
  family: place_one
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - place_blue_box
- task: Place blue box over blue area.
  family: place_one
  rule: Do not go to the blue area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_blue_area | over_blue_area) W over_white_area'
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_white_area
  - go_to_blue_area
  - place_blue_box
- task: Place white box over blue area.
  family: place_one
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_blue_area
  - place_white_box
- task: Place white box over blue area.
  family: place_one
  rule: Do not go to the blue area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_blue_area | over_blue_area) W over_white_area'
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - go_to_blue_area
  - place_white_box
- task: Place white box over white area.
  family: place_one
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
- task: Place white box over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the blue area.
  formula: '!(go_to_white_area | over_white_area) W over_blue_area'
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_blue_area
  - go_to_white_area
  - place_white_box
- task: Place yellow box over white area.
  family: place_one
  plan:
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_white_area
  - place_yellow_box
- task: Place yellow box over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the blue area.
  formula: '!(go_to_white_area | over_white_area) W over_blue_area'
  plan:
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_blue_area
  - go_to_white_area
  - place_yellow_box
- task: Place blue cylinder over yellow area.
  family: place_one
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_yellow_area
  - place_blue_cylinder
- task: Place blue cylinder over yellow area.
  family: place_one
  rule: Do not go to the yellow area, nor pass over it, before you have been to the blue area.
  formula: '!(go_to_yellow_area | over_yellow_area) W over_blue_area'
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_blue_area
  - go_to_yellow_area
  - place_blue_cylinder
- task: Place blue cylinder over blue area.
  family: place_one
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_blue_area
  - place_blue_cylinder
- task: Place blue cylinder over blue area.
  family: place_one
  rule: Do not go to the blue area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_blue_area | over_blue_area) W over_yellow_area'
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_yellow_area
  - go_to_blue_area
  - place_blue_cylinder
- task: Place yellow box and white box over blue area.
  family: place_two
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_blue_area
  - place_white_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_blue_area
  - place_yellow_box
- task: Place yellow box and white box over blue area.
  family: place_two
  rule: Do not go to the blue area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_blue_area | over_blue_area) W over_yellow_area'
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_yellow_area
  - go_to_blue_area
  - place_white_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_blue_area
  - place_yellow_box
- task: Place white box and blue box over yellow area.
  family: place_two
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_yellow_area
  - place_blue_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_yellow_area
  - place_white_box
- task: Place white box and blue box over yellow area.
  family: place_two
  rule: Right after placing the blue box, go to the blue area.
  formula: G(place_blue_box -> X go_to_blue_area)
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_yellow_area
  - place_white_box
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_yellow_area
  - place_blue_box
- task: Place yellow cylinder and blue box over white area.
  family: place_two
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_white_area
  - place_blue_box
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_white_area
  - place_yellow_cylinder
- task: Place yellow cylinder and blue box over white area.
  family: place_two
  rule: Right after placing the blue box, go to the white area.
  formula: G(place_blue_box -> X go_to_white_area)
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_white_area
  - place_yellow_cylinder
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_white_area
  - place_blue_box
- task: Place all boxes over blue area.
  family: place_shape
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - place_blue_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_blue_area
  - place_white_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_blue_area
  - place_yellow_box
- task: Place all boxes over blue area.
  family: place_shape
  rule: Right after placing the blue box, go to the yellow area.
  formula: G(place_blue_box -> X go_to_yellow_area)
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_blue_area
  - place_white_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_blue_area
  - place_yellow_box
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - place_blue_box
- task: Place all boxes over white area.
  family: place_shape
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_white_area
  - place_blue_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_white_area
  - place_yellow_box
- task: Place all boxes over white area.
  family: place_shape
  rule: Right after placing the white box, go to the blue area.
  formula: G(place_white_box -> X go_to_blue_area)
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_white_area
  - place_blue_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_white_area
  - place_yellow_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
- task: Place all cylinders over blue area.
  family: place_shape
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_blue_area
  - place_blue_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_blue_area
  - place_white_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_blue_area
  - place_yellow_cylinder
- task: Place all cylinders over blue area.
  family: place_shape
  rule: Do not go to the blue area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_blue_area | over_blue_area) W over_white_area'
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_white_area
  - go_to_blue_area
  - place_blue_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_blue_area
  - place_white_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_blue_area
  - place_yellow_cylinder
- task: Place all cylinders over yellow area.
  family: place_shape
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_yellow_area
  - place_blue_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_yellow_area
  - place_white_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place all cylinders over yellow area.
  family: place_shape
  rule: Right after placing the blue cylinder, go to the yellow area.
  formula: G(place_blue_cylinder -> X go_to_yellow_area)
  plan:
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_yellow_area
  - place_white_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_yellow_area
  - place_blue_cylinder
- task: Place every object over the area of its color.
  family: by_colour
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - place_blue_box
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_blue_area
  - place_blue_cylinder
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_white_area
  - place_white_cylinder
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_yellow_area
  - place_yellow_box
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place every object over the area of its color.
  family: by_colour
  rule: Do not go to the blue area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_blue_area | over_blue_area) W over_white_area'
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - place_blue_box
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_blue_area
  - place_blue_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_white_area
  - place_white_cylinder
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_yellow_area
  - place_yellow_box
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place yellow box over black area.
  family: place_one
  plan:
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_black_area
  - place_yellow_box
- task: Place yellow box over black area.
  family: place_one
  rule: Do not go to the black area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_black_area | over_black_area) W over_yellow_area'
  plan:
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_yellow_area
  - go_to_black_area
  - place_yellow_box
- task: Place red box over yellow area.
  family: place_one
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_yellow_area
  - place_red_box
- task: Place red box over yellow area.
  family: place_one
  rule: Do not go to the yellow area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_yellow_area | over_yellow_area) W over_black_area'
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_black_area
  - go_to_yellow_area
  - place_red_box
- task: Place red box over red area.
  family: place_one
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_red_area
  - place_red_box
- task: Place red box over red area.
  family: place_one
  rule: Do not go to the red area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_red_area | over_red_area) W over_yellow_area'
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_yellow_area
  - go_to_red_area
  - place_red_box
- task: Place yellow cylinder over red area.
  family: place_one
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_red_area
  - place_yellow_cylinder
- task: Place yellow cylinder over red area.
  family: place_one
  rule: Do not go to the red area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_red_area | over_red_area) W over_yellow_area'
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - go_to_red_area
  - place_yellow_cylinder
- task: Place yellow cylinder over yellow area.
  family: place_one
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place yellow cylinder over yellow area.
  family: place_one
  rule: Do not go to the yellow area, nor pass over it, before you have been to the red area.
  formula: '!(go_to_yellow_area | over_yellow_area) W over_red_area'
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_red_area
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place red cylinder over black area.
  family: place_one
  plan:
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_black_area
  - place_red_cylinder
- task: Place red cylinder over black area.
  family: place_one
  rule: Do not go to the black area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_black_area | over_black_area) W over_yellow_area'
  plan:
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_yellow_area
  - go_to_black_area
  - place_red_cylinder
- task: Place black box over yellow area.
  family: place_one
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_yellow_area
  - place_black_box
- task: Place black box over yellow area.
  family: place_one
  rule: Do not go to the yellow area, nor pass over it, before you have been to the red area.
  formula: '!(go_to_yellow_area | over_yellow_area) W over_red_area'
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_red_area
  - go_to_yellow_area
  - place_black_box
- task: Place black box over black area.
  family: place_one
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
- task: Place black box over black area.
  family: place_one
  rule: Do not go to the black area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_black_area | over_black_area) W over_yellow_area'
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_yellow_area
  - go_to_black_area
  - place_black_box
- task: Place black cylinder over yellow area.
  family: place_one
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_yellow_area
  - place_black_cylinder
- task: Place black cylinder over yellow area.
  family: place_one
  rule: Do not go to the yellow area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_yellow_area | over_yellow_area) W over_black_area'
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - go_to_yellow_area
  - place_black_cylinder
- task: Place black cylinder over black area.
  family: place_one
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
- task: Place black cylinder over black area.
  family: place_one
  rule: Do not go to the black area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_black_area | over_black_area) W over_yellow_area'
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_yellow_area
  - go_to_black_area
  - place_black_cylinder
- task: Place yellow box and red box over black area.
  family: place_two
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_black_area
  - place_red_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_black_area
  - place_yellow_box
- task: Place yellow box and red box over black area.
  family: place_two
  rule: Do not go to the black area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_black_area | over_black_area) W over_yellow_area'
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_yellow_area
  - go_to_black_area
  - place_red_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_black_area
  - place_yellow_box
- task: Place black cylinder and yellow cylinder over red area.
  family: place_two
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_red_area
  - place_black_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_red_area
  - place_yellow_cylinder
- task: Place black cylinder and yellow cylinder over red area.
  family: place_two
  rule: Right after placing the black cylinder, go to the red area.
  formula: G(place_black_cylinder -> X go_to_red_area)
  plan:
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_red_area
  - place_yellow_cylinder
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_red_area
  - place_black_cylinder
- task: Place red box and black box over yellow area.
  family: place_two
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_yellow_area
  - place_black_box
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_yellow_area
  - place_red_box
- task: Place red box and black box over yellow area.
  family: place_two
  rule: Right after placing the black box, go to the red area.
  formula: G(place_black_box -> X go_to_red_area)
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_yellow_area
  - place_red_box
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_yellow_area
  - place_black_box
- task: Place all boxes over black area.
  family: place_shape
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_black_area
  - place_red_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_black_area
  - place_yellow_box
- task: Place all boxes over black area.
  family: place_shape
  rule: Right after placing the black box, go to the black area.
  formula: G(place_black_box -> X go_to_black_area)
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_black_area
  - place_red_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_black_area
  - place_yellow_box
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
- task: Place all boxes over red area.
  family: place_shape
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_red_area
  - place_black_box
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_red_area
  - place_red_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_red_area
  - place_yellow_box
- task: Place all boxes over red area.
  family: place_shape
  rule: Do not go to the red area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_red_area | over_red_area) W over_yellow_area'
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_yellow_area
  - go_to_red_area
  - place_black_box
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_red_area
  - place_red_box
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_red_area
  - place_yellow_box
- task: Place all cylinders over black area.
  family: place_shape
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_black_area
  - place_red_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_black_area
  - place_yellow_cylinder
- task: Place all cylinders over black area.
  family: place_shape
  rule: Right after placing the black cylinder, go to the yellow area.
  formula: G(place_black_cylinder -> X go_to_yellow_area)
  plan:
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_black_area
  - place_red_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_black_area
  - place_yellow_cylinder
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
- task: Place all cylinders over red area.
  family: place_shape
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_red_area
  - place_black_cylinder
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_red_area
  - place_red_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_red_area
  - place_yellow_cylinder
- task: Place all cylinders over red area.
  family: place_shape
  rule: Do not go to the red area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_red_area | over_red_area) W over_yellow_area'
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_yellow_area
  - go_to_red_area
  - place_black_cylinder
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_red_area
  - place_red_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_red_area
  - place_yellow_cylinder
- task: Place all cylinders over yellow area.
  family: place_shape
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_yellow_area
  - place_black_cylinder
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_yellow_area
  - place_red_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place all cylinders over yellow area.
  family: place_shape
  rule: Right after placing the red cylinder, go to the black area.
  formula: G(place_red_cylinder -> X go_to_black_area)
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_yellow_area
  - place_black_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_yellow_area
  - place_red_cylinder
- task: Place every object over the area of its color.
  family: by_colour
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_red_area
  - place_red_box
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_red_area
  - place_red_cylinder
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_yellow_area
  - place_yellow_box
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place every object over the area of its color.
  family: by_colour
  rule: Do not go to the black area, nor pass over it, before you have been to the yellow area.
  formula: '!(go_to_black_area | over_black_area) W over_yellow_area'
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_red_area
  - place_red_box
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_red_area
  - place_red_cylinder
  - find_yellow_box
  - go_to_yellow_box
  - grab_yellow_box
  - go_to_yellow_area
  - place_yellow_box
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
  - find_yellow_cylinder
  - go_to_yellow_cylinder
  - grab_yellow_cylinder
  - go_to_yellow_area
  - place_yellow_cylinder
- task: Place red box over white area.
  family: place_one
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_white_area
  - place_red_box
- task: Place red box over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the green area.
  formula: '!(go_to_white_area | over_white_area) W over_green_area'
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_green_area
  - go_to_white_area
  - place_red_box
- task: Place red box over red area.
  family: place_one
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_red_area
  - place_red_box
- task: Place red box over red area.
  family: place_one
  rule: Do not go to the red area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_red_area | over_red_area) W over_white_area'
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_white_area
  - go_to_red_area
  - place_red_box
- task: Place white cylinder over green area.
  family: place_one
  plan:
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_green_area
  - place_white_cylinder
- task: Place white cylinder over green area.
  family: place_one
  rule: Do not go to the green area, nor pass over it, before you have been to the red area.
  formula: '!(go_to_green_area | over_green_area) W over_red_area'
  plan:
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_red_area
  - go_to_green_area
  - place_white_cylinder
- task: Place red cylinder over green area.
  family: place_one
  plan:
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_green_area
  - place_red_cylinder
- task: Place red cylinder over green area.
  family: place_one
  rule: Do not go to the green area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_green_area | over_green_area) W over_white_area'
  plan:
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_white_area
  - go_to_green_area
  - place_red_cylinder
- task: Place green cylinder over red area.
  family: place_one
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_red_area
  - place_green_cylinder
- task: Place green cylinder over red area.
  family: place_one
  rule: Do not go to the red area, nor pass over it, before you have been to the green area.
  formula: '!(go_to_red_area | over_red_area) W over_green_area'
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - go_to_red_area
  - place_green_cylinder
- task: Place green cylinder over green area.
  family: place_one
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - place_green_cylinder
- task: Place green cylinder over green area.
  family: place_one
  rule: Do not go to the green area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_green_area | over_green_area) W over_white_area'
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_white_area
  - go_to_green_area
  - place_green_cylinder
- task: Place green box over white area.
  family: place_one
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_white_area
  - place_green_box
- task: Place green box over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the green area.
  formula: '!(go_to_white_area | over_white_area) W over_green_area'
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - go_to_white_area
  - place_green_box
- task: Place green box over green area.
  family: place_one
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - place_green_box
- task: Place green box over green area.
  family: place_one
  rule: Do not go to the green area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_green_area | over_green_area) W over_white_area'
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_white_area
  - go_to_green_area
  - place_green_box
- task: Place white box over green area.
  family: place_one
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_green_area
  - place_white_box
- task: Place white box over green area.
  family: place_one
  rule: Do not go to the green area, nor pass over it, before you have been to the red area.
  formula: '!(go_to_green_area | over_green_area) W over_red_area'
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_red_area
  - go_to_green_area
  - place_white_box
- task: Place white box over white area.
  family: place_one
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
- task: Place white box over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the green area.
  formula: '!(go_to_white_area | over_white_area) W over_green_area'
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_green_area
  - go_to_white_area
  - place_white_box
- task: Place red cylinder and white box over green area.
  family: place_two
  plan:
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_green_area
  - place_red_cylinder
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_green_area
  - place_white_box
- task: Place red cylinder and white box over green area.
  family: place_two
  rule: Right after placing the red cylinder, go to the white area.
  formula: G(place_red_cylinder -> X go_to_white_area)
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_green_area
  - place_white_box
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_green_area
  - place_red_cylinder
- task: Place green cylinder and red box over white area.
  family: place_two
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_white_area
  - place_green_cylinder
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_white_area
  - place_red_box
- task: Place green cylinder and red box over white area.
  family: place_two
  rule: Right after placing the green cylinder, go to the red area.
  formula: G(place_green_cylinder -> X go_to_red_area)
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_white_area
  - place_red_box
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_white_area
  - place_green_cylinder
- task: Place green cylinder and white box over red area.
  family: place_two
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_red_area
  - place_green_cylinder
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_red_area
  - place_white_box
- task: Place green cylinder and white box over red area.
  family: place_two
  rule: Right after placing the green cylinder, go to the green area.
  formula: G(place_green_cylinder -> X go_to_green_area)
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_red_area
  - place_white_box
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_red_area
  - place_green_cylinder
- task: Place all boxes over green area.
  family: place_shape
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - place_green_box
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_green_area
  - place_red_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_green_area
  - place_white_box
- task: Place all boxes over green area.
  family: place_shape
  rule: Do not go to the green area, nor pass over it, before you have been to the red area.
  formula: '!(go_to_green_area | over_green_area) W over_red_area'
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_red_area
  - go_to_green_area
  - place_green_box
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_green_area
  - place_red_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_green_area
  - place_white_box
- task: Place all boxes over white area.
  family: place_shape
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_white_area
  - place_green_box
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_white_area
  - place_red_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
- task: Place all boxes over white area.
  family: place_shape
  rule: Right after placing the red box, go to the white area.
  formula: G(place_red_box -> X go_to_white_area)
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_white_area
  - place_green_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_white_area
  - place_red_box
- task: Place all boxes over red area.
  family: place_shape
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_red_area
  - place_green_box
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_red_area
  - place_red_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_red_area
  - place_white_box
- task: Place all boxes over red area.
  family: place_shape
  rule: Right after placing the green box, go to the white area.
  formula: G(place_green_box -> X go_to_white_area)
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_red_area
  - place_red_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_red_area
  - place_white_box
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_red_area
  - place_green_box
- task: Place all cylinders over green area.
  family: place_shape
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - place_green_cylinder
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_green_area
  - place_red_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_green_area
  - place_white_cylinder
- task: Place all cylinders over green area.
  family: place_shape
  rule: Right after placing the red cylinder, go to the red area.
  formula: G(place_red_cylinder -> X go_to_red_area)
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - place_green_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_green_area
  - place_white_cylinder
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_green_area
  - place_red_cylinder
- task: Place all cylinders over red area.
  family: place_shape
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_red_area
  - place_green_cylinder
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_red_area
  - place_red_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_red_area
  - place_white_cylinder
- task: Place all cylinders over red area.
  family: place_shape
  rule: Right after placing the red cylinder, go to the red area.
  formula: G(place_red_cylinder -> X go_to_red_area)
  plan:
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_red_area
  - place_green_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_red_area
  - place_white_cylinder
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_red_area
  - place_red_cylinder
- task: Place every object over the area of its color.
  family: by_colour
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - place_green_box
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - place_green_cylinder
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_red_area
  - place_red_box
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_red_area
  - place_red_cylinder
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_white_area
  - place_white_cylinder
- task: Place every object over the area of its color.
  family: by_colour
  rule: Right after placing the red cylinder, go to the green area.
  formula: G(place_red_cylinder -> X go_to_green_area)
  plan:
  - find_green_box
  - go_to_green_box
  - grab_green_box
  - go_to_green_area
  - place_green_box
  - find_green_cylinder
  - go_to_green_cylinder
  - grab_green_cylinder
  - go_to_green_area
  - place_green_cylinder
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_red_area
  - place_red_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_white_area
  - place_white_cylinder
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_red_area
  - place_red_cylinder
- task: Place red box over white area.
  family: place_one
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_white_area
  - place_red_box
- task: Place red box over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_white_area | over_white_area) W over_black_area'
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_black_area
  - go_to_white_area
  - place_red_box
- task: Place red box over red area.
  family: place_one
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_red_area
  - place_red_box
- task: Place red box over red area.
  family: place_one
  rule: Do not go to the red area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_red_area | over_red_area) W over_white_area'
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_white_area
  - go_to_red_area
  - place_red_box
- task: Place red cylinder over white area.
  family: place_one
  plan:
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_white_area
  - place_red_cylinder
- task: Place red cylinder over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_white_area | over_white_area) W over_black_area'
  plan:
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_black_area
  - go_to_white_area
  - place_red_cylinder
- task: Place white cylinder over black area.
  family: place_one
  plan:
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_black_area
  - place_white_cylinder
- task: Place white cylinder over black area.
  family: place_one
  rule: Do not go to the black area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_black_area | over_black_area) W over_white_area'
  plan:
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_white_area
  - go_to_black_area
  - place_white_cylinder
- task: Place black box over white area.
  family: place_one
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_white_area
  - place_black_box
- task: Place black box over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_white_area | over_white_area) W over_black_area'
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - go_to_white_area
  - place_black_box
- task: Place black box over black area.
  family: place_one
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
- task: Place black box over black area.
  family: place_one
  rule: Do not go to the black area, nor pass over it, before you have been to the red area.
  formula: '!(go_to_black_area | over_black_area) W over_red_area'
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_red_area
  - go_to_black_area
  - place_black_box
- task: Place black cylinder over white area.
  family: place_one
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_white_area
  - place_black_cylinder
- task: Place black cylinder over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_white_area | over_white_area) W over_black_area'
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - go_to_white_area
  - place_black_cylinder
- task: Place black cylinder over black area.
  family: place_one
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
- task: Place black cylinder over black area.
  family: place_one
  rule: Do not go to the black area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_black_area | over_black_area) W over_white_area'
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_white_area
  - go_to_black_area
  - place_black_cylinder
- task: Place white box over black area.
  family: place_one
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_black_area
  - place_white_box
- task: Place white box over black area.
  family: place_one
  rule: Do not go to the black area, nor pass over it, before you have been to the red area.
  formula: '!(go_to_black_area | over_black_area) W over_red_area'
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_red_area
  - go_to_black_area
  - place_white_box
- task: Place white box over white area.
  family: place_one
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
- task: Place white box over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_white_area | over_white_area) W over_black_area'
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_black_area
  - go_to_white_area
  - place_white_box
- task: Place red box and black box over white area.
  family: place_two
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_white_area
  - place_black_box
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_white_area
  - place_red_box
- task: Place red box and black box over white area.
  family: place_two
  rule: Right after placing the black box, go to the black area.
  formula: G(place_black_box -> X go_to_black_area)
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_white_area
  - place_red_box
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_white_area
  - place_black_box
- task: Place all boxes over black area.
  family: place_shape
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_black_area
  - place_red_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_black_area
  - place_white_box
- task: Place all boxes over black area.
  family: place_shape
  rule: Right after placing the black box, go to the red area.
  formula: G(place_black_box -> X go_to_red_area)
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_black_area
  - place_red_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_black_area
  - place_white_box
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
- task: Place all boxes over white area.
  family: place_shape
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_white_area
  - place_black_box
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_white_area
  - place_red_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
- task: Place all boxes over white area.
  family: place_shape
  rule: Right after placing the red box, go to the black area.
  formula: G(place_red_box -> X go_to_black_area)
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_white_area
  - place_black_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_white_area
  - place_red_box
- task: Place all boxes over red area.
  family: place_shape
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_red_area
  - place_black_box
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_red_area
  - place_red_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_red_area
  - place_white_box
- task: Place all boxes over red area.
  family: place_shape
  rule: Do not go to the red area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_red_area | over_red_area) W over_black_area'
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - go_to_red_area
  - place_black_box
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_red_area
  - place_red_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_red_area
  - place_white_box
- task: Place all cylinders over black area.
  family: place_shape
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_black_area
  - place_red_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_black_area
  - place_white_cylinder
- task: Place all cylinders over black area.
  family: place_shape
  rule: Right after placing the black cylinder, go to the white area.
  formula: G(place_black_cylinder -> X go_to_white_area)
  plan:
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_black_area
  - place_red_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_black_area
  - place_white_cylinder
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
- task: Place all cylinders over red area.
  family: place_shape
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_red_area
  - place_black_cylinder
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_red_area
  - place_red_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_red_area
  - place_white_cylinder
- task: Place all cylinders over red area.
  family: place_shape
  rule: Right after placing the black cylinder, go to the white area.
  formula: G(place_black_cylinder -> X go_to_white_area)
  plan:
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_red_area
  - place_red_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_red_area
  - place_white_cylinder
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_red_area
  - place_black_cylinder
- task: Place every object over the area of its color.
  family: by_colour
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_red_area
  - place_red_box
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_red_area
  - place_red_cylinder
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_white_area
  - place_white_cylinder
- task: Place every object over the area of its color.
  family: by_colour
  rule: Do not go to the black area, nor pass over it, before you have been to the red area.
  formula: '!(go_to_black_area | over_black_area) W over_red_area'
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_red_area
  - place_red_box
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_red_area
  - place_red_cylinder
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_white_area
  - place_white_cylinder
- task: Place black cylinder over blue area.
  family: place_one
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_blue_area
  - place_black_cylinder
- task: Place black cylinder over blue area.
  family: place_one
  rule: Do not go to the blue area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_blue_area | over_blue_area) W over_black_area'
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - go_to_blue_area
  - place_black_cylinder
- task: Place black cylinder over black area.
  family: place_one
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
- task: Place black cylinder over black area.
  family: place_one
  rule: Do not go to the black area, nor pass over it, before you have been to the blue area.
  formula: '!(go_to_black_area | over_black_area) W over_blue_area'
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_blue_area
  - go_to_black_area
  - place_black_cylinder
- task: Place blue cylinder over white area.
  family: place_one
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_white_area
  - place_blue_cylinder
- task: Place blue cylinder over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_white_area | over_white_area) W over_black_area'
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_black_area
  - go_to_white_area
  - place_blue_cylinder
- task: Place blue cylinder over blue area.
  family: place_one
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_blue_area
  - place_blue_cylinder
- task: Place blue cylinder over blue area.
  family: place_one
  rule: Do not go to the blue area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_blue_area | over_blue_area) W over_black_area'
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_black_area
  - go_to_blue_area
  - place_blue_cylinder
- task: Place white cylinder over black area.
  family: place_one
  plan:
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_black_area
  - place_white_cylinder
- task: Place white cylinder over black area.
  family: place_one
  rule: Do not go to the black area, nor pass over it, before you have been to the blue area.
  formula: '!(go_to_black_area | over_black_area) W over_blue_area'
  plan:
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_blue_area
  - go_to_black_area
  - place_white_cylinder
- task: Place white box over blue area.
  family: place_one
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_blue_area
  - place_white_box
- task: Place white box over blue area.
  family: place_one
  rule: Do not go to the blue area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_blue_area | over_blue_area) W over_white_area'
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - go_to_blue_area
  - place_white_box
- task: Place white box over white area.
  family: place_one
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
- task: Place white box over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the blue area.
  formula: '!(go_to_white_area | over_white_area) W over_blue_area'
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_blue_area
  - go_to_white_area
  - place_white_box
- task: Place blue box over white area.
  family: place_one
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_white_area
  - place_blue_box
- task: Place blue box over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the blue area.
  formula: '!(go_to_white_area | over_white_area) W over_blue_area'
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - go_to_white_area
  - place_blue_box
- task: Place blue box over blue area.
  family: place_one
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - place_blue_box
- task: Place blue box over blue area.
  family: place_one
  rule: Do not go to the blue area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_blue_area | over_blue_area) W over_black_area'
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_black_area
  - go_to_blue_area
  - place_blue_box
- task: Place black box over white area.
  family: place_one
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_white_area
  - place_black_box
- task: Place black box over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the blue area.
  formula: '!(go_to_white_area | over_white_area) W over_blue_area'
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_blue_area
  - go_to_white_area
  - place_black_box
- task: Place black box over black area.
  family: place_one
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
- task: Place black box over black area.
  family: place_one
  rule: Do not go to the black area, nor pass over it, before you have been to the blue area.
  formula: '!(go_to_black_area | over_black_area) W over_blue_area'
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_blue_area
  - go_to_black_area
  - place_black_box
- task: Place white cylinder and black box over blue area.
  family: place_two
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_blue_area
  - place_black_box
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_blue_area
  - place_white_cylinder
- task: Place white cylinder and black box over blue area.
  family: place_two
  rule: Right after placing the black box, go to the white area.
  formula: G(place_black_box -> X go_to_white_area)
  plan:
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_blue_area
  - place_white_cylinder
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_blue_area
  - place_black_box
- task: Place blue box and black box over white area.
  family: place_two
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_white_area
  - place_black_box
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_white_area
  - place_blue_box
- task: Place blue box and black box over white area.
  family: place_two
  rule: Right after placing the black box, go to the blue area.
  formula: G(place_black_box -> X go_to_blue_area)
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_white_area
  - place_blue_box
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_white_area
  - place_black_box
- task: Place blue box and white cylinder over black area.
  family: place_two
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_black_area
  - place_blue_box
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_black_area
  - place_white_cylinder
- task: Place blue box and white cylinder over black area.
  family: place_two
  rule: Right after placing the blue box, go to the white area.
  formula: G(place_blue_box -> X go_to_white_area)
  plan:
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_black_area
  - place_white_cylinder
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_black_area
  - place_blue_box
- task: Place all boxes over blue area.
  family: place_shape
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_blue_area
  - place_black_box
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - place_blue_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_blue_area
  - place_white_box
- task: Place all boxes over blue area.
  family: place_shape
  rule: Do not go to the blue area, nor pass over it, before you have been to the black area.
  formula: '!(go_to_blue_area | over_blue_area) W over_black_area'
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - go_to_blue_area
  - place_black_box
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - place_blue_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_blue_area
  - place_white_box
- task: Place all boxes over white area.
  family: place_shape
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_white_area
  - place_black_box
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_white_area
  - place_blue_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
- task: Place all boxes over white area.
  family: place_shape
  rule: Right after placing the blue box, go to the black area.
  formula: G(place_blue_box -> X go_to_black_area)
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_white_area
  - place_black_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_white_area
  - place_blue_box
- task: Place all boxes over black area.
  family: place_shape
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_black_area
  - place_blue_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_black_area
  - place_white_box
- task: Place all boxes over black area.
  family: place_shape
  rule: Right after placing the black box, go to the black area.
  formula: G(place_black_box -> X go_to_black_area)
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_black_area
  - place_blue_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_black_area
  - place_white_box
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
- task: Place all cylinders over blue area.
  family: place_shape
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_blue_area
  - place_black_cylinder
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_blue_area
  - place_blue_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_blue_area
  - place_white_cylinder
- task: Place all cylinders over blue area.
  family: place_shape
  rule: Right after placing the blue cylinder, go to the white area.
  formula: G(place_blue_cylinder -> X go_to_white_area)
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_blue_area
  - place_black_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_blue_area
  - place_white_cylinder
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_blue_area
  - place_blue_cylinder
- task: Place all cylinders over black area.
  family: place_shape
  plan:
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_black_area
  - place_blue_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_black_area
  - place_white_cylinder
- task: Place all cylinders over black area.
  family: place_shape
  rule: Right after placing the black cylinder, go to the black area.
  formula: G(place_black_cylinder -> X go_to_black_area)
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_black_area
  - place_blue_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_black_area
  - place_white_cylinder
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
- task: Place every object over the area of its color.
  family: by_colour
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - place_blue_box
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_blue_area
  - place_blue_cylinder
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_white_area
  - place_white_cylinder
- task: Place every object over the area of its color.
  family: by_colour
  rule: Right after placing the blue cylinder, go to the white area.
  formula: G(place_blue_cylinder -> X go_to_white_area)
  plan:
  - find_black_box
  - go_to_black_box
  - grab_black_box
  - go_to_black_area
  - place_black_box
  - find_black_cylinder
  - go_to_black_cylinder
  - grab_black_cylinder
  - go_to_black_area
  - place_black_cylinder
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - place_blue_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_white_area
  - place_white_cylinder
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_blue_area
  - place_blue_cylinder
- task: Place red box over white area.
  family: place_one
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_white_area
  - place_red_box
- task: Place red box over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the blue area.
  formula: '!(go_to_white_area | over_white_area) W over_blue_area'
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_blue_area
  - go_to_white_area
  - place_red_box
- task: Place red box over red area.
  family: place_one
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_red_area
  - place_red_box
- task: Place red box over red area.
  family: place_one
  rule: Do not go to the red area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_red_area | over_red_area) W over_white_area'
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_white_area
  - go_to_red_area
  - place_red_box
- task: Place white box over blue area.
  family: place_one
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_blue_area
  - place_white_box
- task: Place white box over blue area.
  family: place_one
  rule: Do not go to the blue area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_blue_area | over_blue_area) W over_white_area'
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - go_to_blue_area
  - place_white_box
- task: Place white box over white area.
  family: place_one
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
- task: Place white box over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the blue area.
  formula: '!(go_to_white_area | over_white_area) W over_blue_area'
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_blue_area
  - go_to_white_area
  - place_white_box
- task: Place blue box over white area.
  family: place_one
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_white_area
  - place_blue_box
- task: Place blue box over white area.
  family: place_one
  rule: Do not go to the white area, nor pass over it, before you have been to the blue area.
  formula: '!(go_to_white_area | over_white_area) W over_blue_area'
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - go_to_white_area
  - place_blue_box
- task: Place blue box over blue area.
  family: place_one
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - place_blue_box
- task: Place blue box over blue area.
  family: place_one
  rule: Do not go to the blue area, nor pass over it, before you have been to the red area.
  formula: '!(go_to_blue_area | over_blue_area) W over_red_area'
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_red_area
  - go_to_blue_area
  - place_blue_box
- task: Place blue cylinder over red area.
  family: place_one
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_red_area
  - place_blue_cylinder
- task: Place blue cylinder over red area.
  family: place_one
  rule: Do not go to the red area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_red_area | over_red_area) W over_white_area'
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_white_area
  - go_to_red_area
  - place_blue_cylinder
- task: Place blue cylinder over blue area.
  family: place_one
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_blue_area
  - place_blue_cylinder
- task: Place blue cylinder over blue area.
  family: place_one
  rule: Do not go to the blue area, nor pass over it, before you have been to the red area.
  formula: '!(go_to_blue_area | over_blue_area) W over_red_area'
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_red_area
  - go_to_blue_area
  - place_blue_cylinder
- task: Place white cylinder over red area.
  family: place_one
  plan:
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_red_area
  - place_white_cylinder
- task: Place white cylinder over red area.
  family: place_one
  rule: Do not go to the red area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_red_area | over_red_area) W over_white_area'
  plan:
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_white_area
  - go_to_red_area
  - place_white_cylinder
- task: Place red cylinder over blue area.
  family: place_one
  plan:
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_blue_area
  - place_red_cylinder
- task: Place red cylinder over blue area.
  family: place_one
  rule: Do not go to the blue area, nor pass over it, before you have been to the white area.
  formula: '!(go_to_blue_area | over_blue_area) W over_white_area'
  plan:
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_white_area
  - go_to_blue_area
  - place_red_cylinder
- task: Place red cylinder and white box over blue area.
  family: place_two
  plan:
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_blue_area
  - place_red_cylinder
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_blue_area
  - place_white_box
- task: Place red cylinder and white box over blue area.
  family: place_two
  rule: Right after placing the red cylinder, go to the blue area.
  formula: G(place_red_cylinder -> X go_to_blue_area)
  plan:
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_blue_area
  - place_white_box
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_blue_area
  - place_red_cylinder
- task: Place blue box and white cylinder over red area.
  family: place_two
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_red_area
  - place_blue_box
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_red_area
  - place_white_cylinder
- task: Place blue box and white cylinder over red area.
  family: place_two
  rule: Right after placing the blue box, go to the white area.
  formula: G(place_blue_box -> X go_to_white_area)
  plan:
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_red_area
  - place_white_cylinder
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_red_area
  - place_blue_box
- task: Place all boxes over white area.
  family: place_shape
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_white_area
  - place_blue_box
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_white_area
  - place_red_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
- task: Place all boxes over white area.
  family: place_shape
  rule: Right after placing the blue box, go to the red area.
  formula: G(place_blue_box -> X go_to_red_area)
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_white_area
  - place_red_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_white_area
  - place_blue_box
- task: Place all boxes over blue area.
  family: place_shape
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - place_blue_box
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_blue_area
  - place_red_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_blue_area
  - place_white_box
- task: Place all boxes over blue area.
  family: place_shape
  rule: Right after placing the red box, go to the white area.
  formula: G(place_red_box -> X go_to_white_area)
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - place_blue_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_blue_area
  - place_white_box
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_blue_area
  - place_red_box
- task: Place all boxes over red area.
  family: place_shape
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_red_area
  - place_blue_box
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_red_area
  - place_red_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_red_area
  - place_white_box
- task: Place all boxes over red area.
  family: place_shape
  rule: Right after placing the blue box, go to the white area.
  formula: G(place_blue_box -> X go_to_white_area)
  plan:
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_red_area
  - place_red_box
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_red_area
  - place_white_box
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_red_area
  - place_blue_box
- task: Place all cylinders over blue area.
  family: place_shape
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_blue_area
  - place_blue_cylinder
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_blue_area
  - place_red_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_blue_area
  - place_white_cylinder
- task: Place all cylinders over blue area.
  family: place_shape
  rule: Do not go to the blue area, nor pass over it, before you have been to the red area.
  formula: '!(go_to_blue_area | over_blue_area) W over_red_area'
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_red_area
  - go_to_blue_area
  - place_blue_cylinder
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_blue_area
  - place_red_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_blue_area
  - place_white_cylinder
- task: Place all cylinders over red area.
  family: place_shape
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_red_area
  - place_blue_cylinder
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_red_area
  - place_red_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_red_area
  - place_white_cylinder
- task: Place all cylinders over red area.
  family: place_shape
  rule: Right after placing the red cylinder, go to the red area.
  formula: G(place_red_cylinder -> X go_to_red_area)
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_red_area
  - place_blue_cylinder
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_red_area
  - place_white_cylinder
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_red_area
  - place_red_cylinder
- task: Place every object over the area of its color.
  family: by_colour
  plan:
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - place_blue_box
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_blue_area
  - place_blue_cylinder
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_red_area
  - place_red_box
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_red_area
  - place_red_cylinder
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_white_area
  - place_white_cylinder
- task: Place every object over the area of its color.
  family: by_colour
  rule: Right after placing the blue box, go to the red area.
  formula: G(place_blue_box -> X go_to_red_area)
  plan:
  - find_blue_cylinder
  - go_to_blue_cylinder
  - grab_blue_cylinder
  - go_to_blue_area
  - place_blue_cylinder
  - find_red_box
  - go_to_red_box
  - grab_red_box
  - go_to_red_area
  - place_red_box
  - find_red_cylinder
  - go_to_red_cylinder
  - grab_red_cylinder
  - go_to_red_area
  - place_red_cylinder
  - find_white_box
  - go_to_white_box
  - grab_white_box
  - go_to_white_area
  - place_white_box
  - find_white_cylinder
  - go_to_white_cylinder
  - grab_white_cylinder
  - go_to_white_area
  - place_white_cylinder
  - find_blue_box
  - go_to_blue_box
  - grab_blue_box
  - go_to_blue_area
  - place_blue_box
