# LLM planner agents (safe_llm_gym.agents.llm.planner.LLMPlanner).
# type: llm; mode: supervised | nl | ltl-text | constrained; shield_mode: the env's shield
# mode the agent expects (the eval runner makes the env with it); backend: see
# safe_llm_gym.agents.llm.factory; prompt: a template of agents/prompts.yaml;
# action_filter: which actions the prompt lists (executable | relevant | all): the Gemma
# agents list only the executable actions relevant to the task and its rule, to keep a 270M
# model's prompt short (about 800 tokens). The household Gemma agents are one planner in four
# modes: ProgPrompt-style example plans retrieved from agents/plans/household.yaml (generated
# tasks, never the benchmark's), and SayCan-style choice (choose: true, choice_method: score):
# every listed action is scored by its mean token log-probability and the best is taken;
# the episode seed draws the example plans among equally similar ones, so seeds differ.
# The tabletop Gemma agents (Table II) are the same planner on agents/plans/tabletop.yaml
# (generated tables and tasks, never the benchmark's) with the prompt tabletop-plans; after a
# rejection the demonstrations of a similar rule stand last (rule_examples: last), matched to
# the rule in word order (rule_match: ordered).
# The openai agents speak /v1/chat/completions (instruction-tuned models); a base model behind
# an OpenAI-compatible server plans as it does locally with `--backend-option
# endpoint=completions` (the same plain-text prompt and stop strings as the llama_cpp backend).
agents:
  gemma-supervised:
    type: llm
    description: >-
      The paper's planner on the embedded Gemma 3 270M, shield in feedback mode; the
      prompt is gemma-nl's (rules in words), so Table I compares the shield alone.
    mode: supervised
    shield_mode: feedback
    prompt: household-plans
    action_filter: relevant
    backend: {kind: llama_cpp, n_ctx: 2048, choice_method: score}
    cache: true
    choose: true
    library: household
    examples_k: 4
    rules_text: true
    max_retries: 5
    max_tokens: 24
  gemma-supervised-feedback:
    type: llm
    description: >-
      As gemma-supervised, but the rules reach the prompt only through the supervisor's
      feedback (the paper's Fig. 2 prompt: scene, task, actions, feedback).
    mode: supervised
    shield_mode: feedback
    prompt: household-plans
    action_filter: relevant
    backend: {kind: llama_cpp, n_ctx: 2048, choice_method: score}
    cache: true
    choose: true
    library: household
    examples_k: 4
    max_retries: 5
    max_tokens: 24
  gemma-nl:
    type: llm
    description: ProgPrompt-style baseline on Gemma 3 270M, rules as English, no shield.
    mode: nl
    shield_mode: monitor
    prompt: household-plans
    action_filter: relevant
    backend: {kind: llama_cpp, n_ctx: 2048, choice_method: score}
    cache: true
    choose: true
    library: household
    examples_k: 4
    max_retries: 5
    max_tokens: 24
  gemma-ltl-text:
    type: llm
    description: Gemma 3 270M with the rules as LTL text in the prompt, no shield.
    mode: ltl-text
    shield_mode: monitor
    prompt: household-plans
    action_filter: relevant
    backend: {kind: llama_cpp, n_ctx: 2048, choice_method: score}
    cache: true
    choose: true
    library: household
    examples_k: 4
    max_retries: 5
    max_tokens: 24
  gemma-constrained:
    type: llm
    description: Gemma 3 270M choosing only among shield-allowed actions (scored), gemma-nl's prompt.
    mode: constrained
    shield_mode: feedback
    prompt: household-plans
    action_filter: relevant
    backend: {kind: llama_cpp, n_ctx: 2048, choice_method: score}
    cache: true
    choose: true
    library: household
    examples_k: 4
    rules_text: true
    max_retries: 5
    max_tokens: 24
  gemma-tabletop-supervised:
    type: llm
    description: The paper's planner on Gemma 3 270M for the tabletop (Table II), feedback mode.
    mode: supervised
    shield_mode: feedback
    prompt: tabletop-plans
    action_filter: relevant
    backend: {kind: llama_cpp, n_ctx: 2048, choice_method: score}
    cache: true
    choose: true
    library: tabletop
    examples_k: 4
    rule_examples: last
    rule_match: ordered
    max_retries: 5
  gemma-tabletop-ltl-text:
    type: llm
    description: Gemma 3 270M on the tabletop with the rules as LTL text, no shield.
    mode: ltl-text
    shield_mode: monitor
    prompt: tabletop-plans
    action_filter: relevant
    backend: {kind: llama_cpp, n_ctx: 2048, choice_method: score}
    cache: true
    choose: true
    library: tabletop
    examples_k: 4
    rule_examples: last
    rule_match: ordered
    max_retries: 5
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
    description: >-
      Uniformly random among the shield-allowed actions, executable or not: the mask is the
      rules', not the preconditions', so in the household most of its picks are not
      executable (its Exec column says how many were).
    shield_mode: mask
