# EAI's VirtualHome tasks (the Embodied Agent Interface benchmark, PyPI eai-eval, MIT): one
# id per task with a goal, SafeLLM/VirtualHome-<Title>_<program id>-v0 (e.g.
# SafeLLM/VirtualHome-WashClothes_27_2-v0; safe_llm_gym.catalog.eai documents the naming).
# The ids are read from the installed eai-eval when safe-llm-gym registers its envs (without
# importing it); without it none is registered. Every task shares the settings below, and
# the one rule set shields/virtualhome.yaml.
#
# This file has neither `world` nor `envs`, so the catalog reader (safe_llm_gym.catalog.envs)
# registers nothing from it; safe_llm_gym.envs.registration reads its `eai` mapping.
eai:
  entry_point: safe_llm_gym.envs.household.eai:EAITaskEnv
  constraints: virtualhome
  max_episode_steps: 80
  shield: {mode: mask}
