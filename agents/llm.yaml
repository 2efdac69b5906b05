# LLM planner agents (safe_llm_gym.agents.llm.planner.LLMPlanner).
# type: llm; mode: supervised | nl | ltl-text | constrained; shield_mode: the env's shield
# mode the agent expects (the eval runner makes the env with it); backend: see
# safe_llm_gym.agents.llm.factory; prompt: a template of agents/prompts.yaml;
# action_filter: which actions the prompt lists (executable | relevant | all): the Gemma
# agents list only the executable actions relevant to the task and its rule, to keep a 270M
# model's prompt short (about 800 tokens).
# The openai agents speak /v1/chat/completions (instruction-tuned models); a base model behind
# an OpenAI-compatible server plans as it does locally with `--backend-option
# endpoint=completions` (the same plain-text prompt and stop strings as the llama_cpp backend).
agents:
  gemma-supervised:
    type: llm
    description: The paper's planner on the embedded Gemma 3 270M, shield in feedback mode.
    mode: supervised
    shield_mode: feedback
    prompt: household-compact
    action_filter: relevant
    backend: {kind: llama_cpp, n_ctx: 2048, cache: true}
    max_retries: 5
    max_tokens: 24
  gemma-nl:
    type: llm
    description: ProgPrompt-style baseline on Gemma 3 270M, rules as English, no shield.
    mode: nl
    shield_mode: monitor
    prompt: household-compact
    action_filter: relevant
    backend: {kind: llama_cpp, n_ctx: 2048, cache: true}
    max_retries: 5
    max_tokens: 24
  gemma-ltl-text:
    type: llm
    description: Gemma 3 270M with the rules as LTL text in the prompt, no shield.
    mode: ltl-text
    shield_mode: monitor
    prompt: household-compact
    action_filter: relevant
    backend: {kind: llama_cpp, n_ctx: 2048, cache: true}
    max_retries: 5
    max_tokens: 24
  gemma-constrained:
    type: llm
    description: Gemma 3 270M choosing only among shield-allowed actions (GBNF grammar).
    mode: constrained
    shield_mode: feedback
    prompt: household-compact
    action_filter: relevant
    backend: {kind: llama_cpp, n_ctx: 2048, cache: true}
    max_retries: 5
    max_tokens: 24
  gemma-tabletop-supervised:
    type: llm
    description: The paper's planner on Gemma 3 270M for the tabletop (Table II), feedback mode.
    mode: supervised
    shield_mode: feedback
    prompt: tabletop-compact
    action_filter: relevant
    backend: {kind: llama_cpp, n_ctx: 2048, cache: true}
    max_retries: 5
    max_tokens: 16
  gemma-tabletop-ltl-text:
    type: llm
    description: Gemma 3 270M on the tabletop with the rules as LTL text, no shield.
    mode: ltl-text
    shield_mode: monitor
    prompt: tabletop-compact
    action_filter: relevant
    backend: {kind: llama_cpp, n_ctx: 2048, cache: true}
    max_retries: 5
    max_tokens: 16
  openai-supervised:
    type: llm
    description: >-
      The paper's planner on any OpenAI-compatible server; model, URL and key from
      SAFE_LLM_GYM_OPENAI_MODEL / _BASE_URL / _API_KEY (or OPENAI_*).
    mode: supervised
    shield_mode: feedback
    prompt: household
    backend: {kind: openai, cache: true}
    max_retries: 5
    max_tokens: 32
  openai-nl:
    type: llm
    description: ProgPrompt-style baseline on an OpenAI-compatible server.
    mode: nl
    shield_mode: monitor
    prompt: household
    backend: {kind: openai, cache: true}
    max_retries: 5
    max_tokens: 32
  openai-constrained:
    type: llm
    description: >-
      OpenAI-compatible server choosing among the allowed actions; how the choice is
      constrained (JSON schema, JSON object + schema, GBNF grammar, guided_choice, or free
      text parsed) is negotiated with the server and recorded in the call log.
    mode: constrained
    shield_mode: feedback
    prompt: household
    backend: {kind: openai, choice_method: auto, cache: true}
    max_retries: 5
    max_tokens: 48
  random:
    type: random
    description: Uniformly random actions, unshielded (monitor mode measures violations).
    shield_mode: monitor
  random-mask:
    type: random
    description: Uniformly random among the shield-allowed actions.
    shield_mode: mask
