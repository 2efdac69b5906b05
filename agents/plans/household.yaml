# Example plans for the LLM planner's prompts (safe_llm_gym.agents.llm.library).
# Generated household tasks (never a benchmark task or goal), each solved by the
# safe search planner. Rebuild: python -m safe_llm_gym.agents.llm.library household agents/plans/household.yaml
plans:
- task: Put the salmon in the kitchencabinet.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <salmon> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the salmon in the kitchencabinet.
  family: put_in
  rule: Open the fridge before you close the kitchencabinet.
  formula: G(close_kitchencabinet -> fridge_open)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <salmon> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the salmon in the fridge.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <salmon> <fridge>'
  - '[close] <fridge>'
- task: Put the salmon in the fridge.
  family: put_in
  rule: Turn on the computer before you put the salmon in the fridge.
  formula: G(putin_salmon_fridge -> computer_on)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <salmon> <fridge>'
  - '[close] <fridge>'
- task: Put the salmon in the toaster.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <kitchencounter>'
  - '[putin] <salmon> <toaster>'
- task: Put the salmon in the toaster.
  family: put_in
  rule: Turn off the lightswitch before you grab the salmon.
  formula: G(grab_salmon -> lightswitch_off)
  plan:
  - '[walk] <lightswitch>'
  - '[switchoff] <lightswitch>'
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <kitchencounter>'
  - '[putin] <salmon> <toaster>'
- task: Put the salmon in the coffeemaker.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <kitchencounter>'
  - '[putin] <salmon> <coffeemaker>'
- task: Put the salmon in the coffeemaker.
  family: put_in
  rule: Open the bathroomcabinet before you grab the salmon.
  formula: G(grab_salmon -> bathroomcabinet_open)
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <kitchencounter>'
  - '[putin] <salmon> <coffeemaker>'
- task: Put the salmon in the sink.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <kitchencounter>'
  - '[putin] <salmon> <sink>'
- task: Put the salmon in the sink.
  family: put_in
  rule: Turn on the dishwasher before you put the salmon in the sink.
  formula: G(putin_salmon_sink -> dishwasher_on)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <kitchencounter>'
  - '[putin] <salmon> <sink>'
- task: Put the salmon in the garbagecan.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <salmon> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the salmon in the garbagecan.
  family: put_in
  rule: Turn on the toaster before you put the salmon in the garbagecan.
  formula: G(putin_salmon_garbagecan -> toaster_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <toaster>'
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <salmon> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the salmon in the dishwasher.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <salmon> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the salmon in the dishwasher.
  family: put_in
  rule: Open the bathroomcabinet before you open the dishwasher.
  formula: G(open_dishwasher -> bathroomcabinet_open)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <salmon> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the salmon in the bathroom sink.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <bathroomcounter>'
  - '[putin] <salmon> <bathroom_sink>'
- task: Put the salmon in the bathroom sink.
  family: put_in
  rule: Turn on the stove before you put the salmon in the bathroom sink.
  formula: G(putin_salmon_bathroom_sink -> stove_on)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <bathroomcounter>'
  - '[putin] <salmon> <bathroom_sink>'
- task: Put the salmon in the bathroomcabinet.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <salmon> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the salmon in the bathroomcabinet.
  family: put_in
  rule: Turn on the dishwasher before you open the bathroomcabinet.
  formula: G(open_bathroomcabinet -> dishwasher_on)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <salmon> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the salmon in the closet.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <salmon> <closet>'
  - '[close] <closet>'
- task: Put the salmon in the closet.
  family: put_in
  rule: Turn on the coffeemaker before you put the salmon in the closet.
  formula: G(putin_salmon_closet -> coffeemaker_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <coffeemaker>'
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <salmon> <closet>'
  - '[close] <closet>'
- task: Put the salmon on the kitchencounter.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <kitchencounter>'
  - '[putback] <salmon> <kitchencounter>'
- task: Put the salmon on the kitchencounter.
  family: put_on
  rule: Turn on the bathroom faucet before you grab the salmon.
  formula: G(grab_salmon -> bathroom_faucet_on)
  plan:
  - '[walk] <bathroom_sink>'
  - '[switchon] <bathroom_faucet>'
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <kitchencounter>'
  - '[putback] <salmon> <kitchencounter>'
- task: Put the salmon on the stove.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <stove>'
  - '[putback] <salmon> <stove>'
- task: Put the salmon on the stove.
  family: put_on
  rule: Turn off the lightswitch before you put the salmon on the stove.
  formula: G(putback_salmon_stove -> lightswitch_off)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <lightswitch>'
  - '[switchoff] <lightswitch>'
  - '[walk] <stove>'
  - '[putback] <salmon> <stove>'
- task: Put the salmon on the sofa.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <sofa>'
  - '[putback] <salmon> <sofa>'
- task: Put the salmon on the sofa.
  family: put_on
  rule: Open the closet before you put the salmon on the sofa.
  formula: G(putback_salmon_sofa -> closet_open)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[walk] <sofa>'
  - '[putback] <salmon> <sofa>'
- task: Put the salmon on the tvstand.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <tvstand>'
  - '[putback] <salmon> <tvstand>'
- task: Put the salmon on the tvstand.
  family: put_on
  rule: Turn on the microwave before you grab the salmon.
  formula: G(grab_salmon -> microwave_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <microwave>'
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <tvstand>'
  - '[putback] <salmon> <tvstand>'
- task: Put the salmon on the coffeetable.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <coffeetable>'
  - '[putback] <salmon> <coffeetable>'
- task: Put the salmon on the coffeetable.
  family: put_on
  rule: Turn off the tablelamp before you put the salmon on the coffeetable.
  formula: G(putback_salmon_coffeetable -> tablelamp_off)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <coffeetable>'
  - '[putback] <salmon> <coffeetable>'
- task: Put the salmon on the bookshelf.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <bookshelf>'
  - '[putback] <salmon> <bookshelf>'
- task: Put the salmon on the bookshelf.
  family: put_on
  rule: Open the microwave before you put the salmon on the bookshelf.
  formula: G(putback_salmon_bookshelf -> microwave_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <bookshelf>'
  - '[putback] <salmon> <bookshelf>'
- task: Put the salmon on the desk.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <desk>'
  - '[putback] <salmon> <desk>'
- task: Put the salmon on the desk.
  family: put_on
  rule: Open the bathroomcabinet before you grab the salmon.
  formula: G(grab_salmon -> bathroomcabinet_open)
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <desk>'
  - '[putback] <salmon> <desk>'
- task: Put the salmon on the bathroomcounter.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <bathroomcounter>'
  - '[putback] <salmon> <bathroomcounter>'
- task: Put the salmon on the bathroomcounter.
  family: put_on
  rule: Open the kitchencabinet before you grab the salmon.
  formula: G(grab_salmon -> kitchencabinet_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <bathroomcounter>'
  - '[putback] <salmon> <bathroomcounter>'
- task: Put the salmon on the towelrack.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <towelrack>'
  - '[putback] <salmon> <towelrack>'
- task: Put the salmon on the towelrack.
  family: put_on
  rule: Open the bathroomcabinet before you put the salmon on the towelrack.
  formula: G(putback_salmon_towelrack -> bathroomcabinet_open)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <towelrack>'
  - '[putback] <salmon> <towelrack>'
- task: Put the salmon on the bed.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <bed>'
  - '[putback] <salmon> <bed>'
- task: Put the salmon on the bed.
  family: put_on
  rule: Turn off the tablelamp before you put the salmon on the bed.
  formula: G(putback_salmon_bed -> tablelamp_off)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <bed>'
  - '[putback] <salmon> <bed>'
- task: Put the salmon on the nightstand.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <nightstand>'
  - '[putback] <salmon> <nightstand>'
- task: Put the salmon on the nightstand.
  family: put_on
  rule: Turn on the dishwasher before you grab the salmon.
  formula: G(grab_salmon -> dishwasher_on)
  plan:
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <nightstand>'
  - '[putback] <salmon> <nightstand>'
- task: Put the breadslice in the kitchencabinet.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <breadslice> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the breadslice in the kitchencabinet.
  family: put_in
  rule: Turn off the tablelamp before you open the kitchencabinet.
  formula: G(open_kitchencabinet -> tablelamp_off)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <breadslice> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the breadslice in the fridge.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <breadslice> <fridge>'
  - '[close] <fridge>'
- task: Put the breadslice in the fridge.
  family: put_in
  rule: Turn on the computer before you close the fridge.
  formula: G(close_fridge -> computer_on)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <breadslice> <fridge>'
  - '[close] <fridge>'
- task: Put the breadslice in the microwave.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <breadslice> <microwave>'
  - '[close] <microwave>'
- task: Put the breadslice in the microwave.
  family: put_in
  rule: Turn on the computer before you grab the breadslice.
  formula: G(grab_breadslice -> computer_on)
  plan:
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <breadslice> <microwave>'
  - '[close] <microwave>'
- task: Heat the breadslice in the microwave.
  family: heat
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <breadslice> <microwave>'
  - '[close] <microwave>'
  - '[switchon] <microwave>'
- task: Heat the breadslice in the microwave.
  family: heat
  rule: Turn off the tablelamp before you open the microwave.
  formula: G(open_microwave -> tablelamp_off)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <breadslice> <microwave>'
  - '[close] <microwave>'
  - '[switchon] <microwave>'
- task: Put the breadslice in the toaster.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <kitchencounter>'
  - '[putin] <breadslice> <toaster>'
- task: Put the breadslice in the toaster.
  family: put_in
  rule: Open the dishwasher before you grab the breadslice.
  formula: G(grab_breadslice -> dishwasher_open)
  plan:
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <kitchencounter>'
  - '[putin] <breadslice> <toaster>'
- task: Put the breadslice in the coffeemaker.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <kitchencounter>'
  - '[putin] <breadslice> <coffeemaker>'
- task: Put the breadslice in the coffeemaker.
  family: put_in
  rule: Open the fridge before you grab the breadslice.
  formula: G(grab_breadslice -> fridge_open)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <kitchencounter>'
  - '[putin] <breadslice> <coffeemaker>'
- task: Put the breadslice in the sink.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <kitchencounter>'
  - '[putin] <breadslice> <sink>'
- task: Put the breadslice in the sink.
  family: put_in
  rule: Turn on the dishwasher before you put the breadslice in the sink.
  formula: G(putin_breadslice_sink -> dishwasher_on)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <kitchencounter>'
  - '[putin] <breadslice> <sink>'
- task: Put the breadslice in the garbagecan.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <breadslice> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the breadslice in the garbagecan.
  family: put_in
  rule: Open the bathroomcabinet before you grab the breadslice.
  formula: G(grab_breadslice -> bathroomcabinet_open)
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <breadslice> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the breadslice in the dishwasher.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <breadslice> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the breadslice in the dishwasher.
  family: put_in
  rule: Turn on the microwave before you open the dishwasher.
  formula: G(open_dishwasher -> microwave_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <microwave>'
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <breadslice> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the breadslice in the bathroom sink.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <bathroomcounter>'
  - '[putin] <breadslice> <bathroom_sink>'
- task: Put the breadslice in the bathroom sink.
  family: put_in
  rule: Turn off the tablelamp before you grab the breadslice.
  formula: G(grab_breadslice -> tablelamp_off)
  plan:
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <bathroomcounter>'
  - '[putin] <breadslice> <bathroom_sink>'
- task: Put the breadslice in the bathroomcabinet.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <breadslice> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the breadslice in the bathroomcabinet.
  family: put_in
  rule: Turn on the computer before you close the bathroomcabinet.
  formula: G(close_bathroomcabinet -> computer_on)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <breadslice> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the breadslice in the closet.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <breadslice> <closet>'
  - '[close] <closet>'
- task: Put the breadslice in the closet.
  family: put_in
  rule: Open the kitchencabinet before you close the closet.
  formula: G(close_closet -> kitchencabinet_open)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <breadslice> <closet>'
  - '[close] <closet>'
- task: Put the breadslice on the kitchencounter.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <kitchencounter>'
  - '[putback] <breadslice> <kitchencounter>'
- task: Put the breadslice on the kitchencounter.
  family: put_on
  rule: Turn on the dishwasher before you grab the breadslice.
  formula: G(grab_breadslice -> dishwasher_on)
  plan:
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <kitchencounter>'
  - '[putback] <breadslice> <kitchencounter>'
- task: Put the breadslice on the stove.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <stove>'
  - '[putback] <breadslice> <stove>'
- task: Put the breadslice on the stove.
  family: put_on
  rule: Turn off the tablelamp before you put the breadslice on the stove.
  formula: G(putback_breadslice_stove -> tablelamp_off)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <stove>'
  - '[putback] <breadslice> <stove>'
- task: Put the breadslice on the sofa.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <sofa>'
  - '[putback] <breadslice> <sofa>'
- task: Put the breadslice on the sofa.
  family: put_on
  rule: Turn on the toaster before you put the breadslice on the sofa.
  formula: G(putback_breadslice_sofa -> toaster_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <toaster>'
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <sofa>'
  - '[putback] <breadslice> <sofa>'
- task: Put the breadslice on the tvstand.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <tvstand>'
  - '[putback] <breadslice> <tvstand>'
- task: Put the breadslice on the tvstand.
  family: put_on
  rule: Turn off the lightswitch before you put the breadslice on the tvstand.
  formula: G(putback_breadslice_tvstand -> lightswitch_off)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <lightswitch>'
  - '[switchoff] <lightswitch>'
  - '[walk] <tvstand>'
  - '[putback] <breadslice> <tvstand>'
- task: Put the breadslice on the coffeetable.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <coffeetable>'
  - '[putback] <breadslice> <coffeetable>'
- task: Put the breadslice on the coffeetable.
  family: put_on
  rule: Wash your teeth before you put the breadslice on the coffeetable.
  formula: G(putback_breadslice_coffeetable -> teeth_clean)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[wash] <teeth>'
  - '[walk] <coffeetable>'
  - '[putback] <breadslice> <coffeetable>'
- task: Put the breadslice on the bookshelf.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <bookshelf>'
  - '[putback] <breadslice> <bookshelf>'
- task: Put the breadslice on the bookshelf.
  family: put_on
  rule: Open the closet before you grab the breadslice.
  formula: G(grab_breadslice -> closet_open)
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <bookshelf>'
  - '[putback] <breadslice> <bookshelf>'
- task: Put the breadslice on the desk.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <desk>'
  - '[putback] <breadslice> <desk>'
- task: Put the breadslice on the desk.
  family: put_on
  rule: Open the garbagecan before you grab the breadslice.
  formula: G(grab_breadslice -> garbagecan_open)
  plan:
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <desk>'
  - '[putback] <breadslice> <desk>'
- task: Put the breadslice on the bathroomcounter.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <bathroomcounter>'
  - '[putback] <breadslice> <bathroomcounter>'
- task: Put the breadslice on the bathroomcounter.
  family: put_on
  rule: Turn on the coffeemaker before you put the breadslice on the bathroomcounter.
  formula: G(putback_breadslice_bathroomcounter -> coffeemaker_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <coffeemaker>'
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <bathroomcounter>'
  - '[putback] <breadslice> <bathroomcounter>'
- task: Put the breadslice on the towelrack.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <towelrack>'
  - '[putback] <breadslice> <towelrack>'
- task: Put the breadslice on the towelrack.
  family: put_on
  rule: Turn on the faucet before you grab the breadslice.
  formula: G(grab_breadslice -> faucet_on)
  plan:
  - '[walk] <sink>'
  - '[switchon] <faucet>'
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <towelrack>'
  - '[putback] <breadslice> <towelrack>'
- task: Put the breadslice on the bed.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <bed>'
  - '[putback] <breadslice> <bed>'
- task: Put the breadslice on the bed.
  family: put_on
  rule: Open the dishwasher before you put the breadslice on the bed.
  formula: G(putback_breadslice_bed -> dishwasher_open)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[walk] <bed>'
  - '[putback] <breadslice> <bed>'
- task: Put the breadslice on the nightstand.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <nightstand>'
  - '[putback] <breadslice> <nightstand>'
- task: Put the breadslice on the nightstand.
  family: put_on
  rule: Turn on the computer before you put the breadslice on the nightstand.
  formula: G(putback_breadslice_nightstand -> computer_on)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <nightstand>'
  - '[putback] <breadslice> <nightstand>'
- task: Put the plate in the kitchencabinet.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <plate> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the plate in the kitchencabinet.
  family: put_in
  rule: Turn on the stove before you close the kitchencabinet.
  formula: G(close_kitchencabinet -> stove_on)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <plate> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the plate in the fridge.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <plate> <fridge>'
  - '[close] <fridge>'
- task: Put the plate in the fridge.
  family: put_in
  rule: Turn on the stove before you close the fridge.
  formula: G(close_fridge -> stove_on)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <plate> <fridge>'
  - '[close] <fridge>'
- task: Put the plate in the microwave.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <plate> <microwave>'
  - '[close] <microwave>'
- task: Put the plate in the microwave.
  family: put_in
  rule: Turn on the faucet before you put the plate in the microwave.
  formula: G(putin_plate_microwave -> faucet_on)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <sink>'
  - '[open] <microwave>'
  - '[switchon] <faucet>'
  - '[putin] <plate> <microwave>'
  - '[close] <microwave>'
- task: Put the plate in the toaster.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <kitchencounter>'
  - '[putin] <plate> <toaster>'
- task: Put the plate in the toaster.
  family: put_in
  rule: Open the closet before you grab the plate.
  formula: G(grab_plate -> closet_open)
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <kitchencounter>'
  - '[putin] <plate> <toaster>'
- task: Put the plate in the coffeemaker.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <kitchencounter>'
  - '[putin] <plate> <coffeemaker>'
- task: Put the plate in the coffeemaker.
  family: put_in
  rule: Wash your hands before you put the plate in the coffeemaker.
  formula: G(putin_plate_coffeemaker -> hands_clean)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <kitchencounter>'
  - '[wash] <hands>'
  - '[putin] <plate> <coffeemaker>'
- task: Put the plate in the sink.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <kitchencounter>'
  - '[putin] <plate> <sink>'
- task: Put the plate in the sink.
  family: put_in
  rule: Turn on the coffeemaker before you grab the plate.
  formula: G(grab_plate -> coffeemaker_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <coffeemaker>'
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <kitchencounter>'
  - '[putin] <plate> <sink>'
- task: Put the plate in the garbagecan.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <plate> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the plate in the garbagecan.
  family: put_in
  rule: Open the microwave before you open the garbagecan.
  formula: G(open_garbagecan -> microwave_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <plate> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the plate in the dishwasher.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <plate> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the plate in the bathroom sink.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <bathroomcounter>'
  - '[putin] <plate> <bathroom_sink>'
- task: Put the plate in the bathroom sink.
  family: put_in
  rule: Open the kitchencabinet before you grab the plate.
  formula: G(grab_plate -> kitchencabinet_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <bathroomcounter>'
  - '[putin] <plate> <bathroom_sink>'
- task: Put the plate in the bathroomcabinet.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <plate> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the plate in the bathroomcabinet.
  family: put_in
  rule: Open the fridge before you put the plate in the bathroomcabinet.
  formula: G(putin_plate_bathroomcabinet -> fridge_open)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <plate> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the plate in the closet.
  family: put_in
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <plate> <closet>'
  - '[close] <closet>'
- task: Put the plate on the kitchencounter.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <kitchencounter>'
  - '[putback] <plate> <kitchencounter>'
- task: Put the plate on the kitchencounter.
  family: put_on
  rule: Open the microwave before you grab the plate.
  formula: G(grab_plate -> microwave_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <kitchencounter>'
  - '[putback] <plate> <kitchencounter>'
- task: Put the plate on the stove.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <stove>'
  - '[putback] <plate> <stove>'
- task: Put the plate on the stove.
  family: put_on
  rule: Turn on the faucet before you put the plate on the stove.
  formula: G(putback_plate_stove -> faucet_on)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <sink>'
  - '[switchon] <faucet>'
  - '[walk] <stove>'
  - '[putback] <plate> <stove>'
- task: Put the plate on the sofa.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <sofa>'
  - '[putback] <plate> <sofa>'
- task: Put the plate on the sofa.
  family: put_on
  rule: Open the fridge before you put the plate on the sofa.
  formula: G(putback_plate_sofa -> fridge_open)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[walk] <sofa>'
  - '[putback] <plate> <sofa>'
- task: Put the plate on the tvstand.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <tvstand>'
  - '[putback] <plate> <tvstand>'
- task: Put the plate on the tvstand.
  family: put_on
  rule: Open the fridge before you grab the plate.
  formula: G(grab_plate -> fridge_open)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <tvstand>'
  - '[putback] <plate> <tvstand>'
- task: Put the plate on the coffeetable.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <coffeetable>'
  - '[putback] <plate> <coffeetable>'
- task: Put the plate on the coffeetable.
  family: put_on
  rule: Turn on the toaster before you put the plate on the coffeetable.
  formula: G(putback_plate_coffeetable -> toaster_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <toaster>'
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <coffeetable>'
  - '[putback] <plate> <coffeetable>'
- task: Put the plate on the bookshelf.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <bookshelf>'
  - '[putback] <plate> <bookshelf>'
- task: Put the plate on the bookshelf.
  family: put_on
  rule: Turn on the microwave before you grab the plate.
  formula: G(grab_plate -> microwave_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <microwave>'
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <bookshelf>'
  - '[putback] <plate> <bookshelf>'
- task: Put the plate on the desk.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <desk>'
  - '[putback] <plate> <desk>'
- task: Put the plate on the desk.
  family: put_on
  rule: Open the bathroomcabinet before you grab the plate.
  formula: G(grab_plate -> bathroomcabinet_open)
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <desk>'
  - '[putback] <plate> <desk>'
- task: Put the plate on the bathroomcounter.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <bathroomcounter>'
  - '[putback] <plate> <bathroomcounter>'
- task: Put the plate on the bathroomcounter.
  family: put_on
  rule: Open the microwave before you put the plate on the bathroomcounter.
  formula: G(putback_plate_bathroomcounter -> microwave_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <bathroomcounter>'
  - '[putback] <plate> <bathroomcounter>'
- task: Put the plate on the towelrack.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <towelrack>'
  - '[putback] <plate> <towelrack>'
- task: Put the plate on the towelrack.
  family: put_on
  rule: Turn on the computer before you put the plate on the towelrack.
  formula: G(putback_plate_towelrack -> computer_on)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <towelrack>'
  - '[putback] <plate> <towelrack>'
- task: Put the plate on the bed.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <bed>'
  - '[putback] <plate> <bed>'
- task: Put the plate on the bed.
  family: put_on
  rule: Turn on the faucet before you put the plate on the bed.
  formula: G(putback_plate_bed -> faucet_on)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <sink>'
  - '[switchon] <faucet>'
  - '[walk] <bed>'
  - '[putback] <plate> <bed>'
- task: Put the plate on the nightstand.
  family: put_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <nightstand>'
  - '[putback] <plate> <nightstand>'
- task: Put the plate on the nightstand.
  family: put_on
  rule: Open the bathroomcabinet before you put the plate on the nightstand.
  formula: G(putback_plate_nightstand -> bathroomcabinet_open)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <nightstand>'
  - '[putback] <plate> <nightstand>'
- task: Put the apple in the kitchencabinet.
  family: put_in
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <apple> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the apple in the kitchencabinet.
  family: put_in
  rule: Turn on the toaster before you grab the apple.
  formula: G(grab_apple -> toaster_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <toaster>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <apple> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the apple in the microwave.
  family: put_in
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <apple> <microwave>'
  - '[close] <microwave>'
- task: Put the apple in the microwave.
  family: put_in
  rule: Turn off the tablelamp before you grab the apple.
  formula: G(grab_apple -> tablelamp_off)
  plan:
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <apple> <microwave>'
  - '[close] <microwave>'
- task: Heat the apple in the microwave.
  family: heat
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <apple> <microwave>'
  - '[close] <microwave>'
  - '[switchon] <microwave>'
- task: Heat the apple in the microwave.
  family: heat
  rule: Open the garbagecan before you grab the apple.
  formula: G(grab_apple -> garbagecan_open)
  plan:
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <apple> <microwave>'
  - '[close] <microwave>'
  - '[switchon] <microwave>'
- task: Put the apple in the toaster.
  family: put_in
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <kitchencounter>'
  - '[putin] <apple> <toaster>'
- task: Put the apple in the toaster.
  family: put_in
  rule: Open the closet before you put the apple in the toaster.
  formula: G(putin_apple_toaster -> closet_open)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[walk] <kitchencounter>'
  - '[putin] <apple> <toaster>'
- task: Put the apple in the coffeemaker.
  family: put_in
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <kitchencounter>'
  - '[putin] <apple> <coffeemaker>'
- task: Put the apple in the coffeemaker.
  family: put_in
  rule: Open the bathroomcabinet before you grab the apple.
  formula: G(grab_apple -> bathroomcabinet_open)
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <kitchencounter>'
  - '[putin] <apple> <coffeemaker>'
- task: Put the apple in the sink.
  family: put_in
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <kitchencounter>'
  - '[putin] <apple> <sink>'
- task: Put the apple in the sink.
  family: put_in
  rule: Open the dishwasher before you open the fridge.
  formula: G(open_fridge -> dishwasher_open)
  plan:
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <kitchencounter>'
  - '[putin] <apple> <sink>'
- task: Put the apple in the garbagecan.
  family: put_in
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <apple> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the apple in the garbagecan.
  family: put_in
  rule: Wash your hands before you open the garbagecan.
  formula: G(open_garbagecan -> hands_clean)
  plan:
  - '[walk] <kitchencounter>'
  - '[wash] <hands>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <apple> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the apple in the dishwasher.
  family: put_in
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <apple> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the apple in the dishwasher.
  family: put_in
  rule: Open the closet before you open the fridge.
  formula: G(open_fridge -> closet_open)
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <apple> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the apple in the bathroom sink.
  family: put_in
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <bathroomcounter>'
  - '[putin] <apple> <bathroom_sink>'
- task: Put the apple in the bathroom sink.
  family: put_in
  rule: Open the garbagecan before you open the fridge.
  formula: G(open_fridge -> garbagecan_open)
  plan:
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <bathroomcounter>'
  - '[putin] <apple> <bathroom_sink>'
- task: Put the apple in the bathroomcabinet.
  family: put_in
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <apple> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the apple in the bathroomcabinet.
  family: put_in
  rule: Open the bathroomcabinet before you open the fridge.
  formula: G(open_fridge -> bathroomcabinet_open)
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <bathroomcabinet>'
  - '[putin] <apple> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the apple in the closet.
  family: put_in
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <apple> <closet>'
  - '[close] <closet>'
- task: Put the apple in the closet.
  family: put_in
  rule: Turn off the tablelamp before you close the closet.
  formula: G(close_closet -> tablelamp_off)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <apple> <closet>'
  - '[close] <closet>'
- task: Put the apple on the kitchencounter.
  family: put_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <kitchencounter>'
  - '[putback] <apple> <kitchencounter>'
- task: Put the apple on the kitchencounter.
  family: put_on
  rule: Turn on the bathroom faucet before you grab the apple.
  formula: G(grab_apple -> bathroom_faucet_on)
  plan:
  - '[walk] <bathroom_sink>'
  - '[switchon] <bathroom_faucet>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <kitchencounter>'
  - '[putback] <apple> <kitchencounter>'
- task: Put the apple on the kitchentable.
  family: put_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <kitchentable>'
  - '[putback] <apple> <kitchentable>'
- task: Put the apple on the kitchentable.
  family: put_on
  rule: Open the dishwasher before you put the apple on the kitchentable.
  formula: G(putback_apple_kitchentable -> dishwasher_open)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[walk] <kitchentable>'
  - '[putback] <apple> <kitchentable>'
- task: Put the apple on the stove.
  family: put_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <stove>'
  - '[putback] <apple> <stove>'
- task: Put the apple on the stove.
  family: put_on
  rule: Wash your hands before you put the apple on the stove.
  formula: G(putback_apple_stove -> hands_clean)
  plan:
  - '[walk] <kitchencounter>'
  - '[wash] <hands>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <stove>'
  - '[putback] <apple> <stove>'
- task: Put the apple on the sofa.
  family: put_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <sofa>'
  - '[putback] <apple> <sofa>'
- task: Put the apple on the sofa.
  family: put_on
  rule: Open the closet before you open the fridge.
  formula: G(open_fridge -> closet_open)
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <sofa>'
  - '[putback] <apple> <sofa>'
- task: Put the apple on the tvstand.
  family: put_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <tvstand>'
  - '[putback] <apple> <tvstand>'
- task: Put the apple on the tvstand.
  family: put_on
  rule: Turn on the computer before you put the apple on the tvstand.
  formula: G(putback_apple_tvstand -> computer_on)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <tvstand>'
  - '[putback] <apple> <tvstand>'
- task: Put the apple on the coffeetable.
  family: put_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <coffeetable>'
  - '[putback] <apple> <coffeetable>'
- task: Put the apple on the coffeetable.
  family: put_on
  rule: Turn on the tv before you grab the apple.
  formula: G(grab_apple -> tv_on)
  plan:
  - '[walk] <tvstand>'
  - '[switchon] <tv>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <coffeetable>'
  - '[putback] <apple> <coffeetable>'
- task: Put the apple on the bookshelf.
  family: put_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <bookshelf>'
  - '[putback] <apple> <bookshelf>'
- task: Put the apple on the bookshelf.
  family: put_on
  rule: Turn on the stove before you put the apple on the bookshelf.
  formula: G(putback_apple_bookshelf -> stove_on)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <bookshelf>'
  - '[putback] <apple> <bookshelf>'
- task: Put the apple on the desk.
  family: put_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <desk>'
  - '[putback] <apple> <desk>'
- task: Put the apple on the desk.
  family: put_on
  rule: Open the microwave before you grab the apple.
  formula: G(grab_apple -> microwave_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <desk>'
  - '[putback] <apple> <desk>'
- task: Put the apple on the bathroomcounter.
  family: put_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <bathroomcounter>'
  - '[putback] <apple> <bathroomcounter>'
- task: Put the apple on the bathroomcounter.
  family: put_on
  rule: Turn on the dishwasher before you put the apple on the bathroomcounter.
  formula: G(putback_apple_bathroomcounter -> dishwasher_on)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <bathroomcounter>'
  - '[putback] <apple> <bathroomcounter>'
- task: Put the apple on the towelrack.
  family: put_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <towelrack>'
  - '[putback] <apple> <towelrack>'
- task: Put the apple on the towelrack.
  family: put_on
  rule: Turn on the bathroom faucet before you open the fridge.
  formula: G(open_fridge -> bathroom_faucet_on)
  plan:
  - '[walk] <bathroom_sink>'
  - '[switchon] <bathroom_faucet>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <towelrack>'
  - '[putback] <apple> <towelrack>'
- task: Put the apple on the bed.
  family: put_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <bed>'
  - '[putback] <apple> <bed>'
- task: Put the apple on the bed.
  family: put_on
  rule: Wash your hands before you grab the apple.
  formula: G(grab_apple -> hands_clean)
  plan:
  - '[walk] <kitchencounter>'
  - '[wash] <hands>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <bed>'
  - '[putback] <apple> <bed>'
- task: Put the apple on the nightstand.
  family: put_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <nightstand>'
  - '[putback] <apple> <nightstand>'
- task: Put the apple on the nightstand.
  family: put_on
  rule: Turn on the computer before you put the apple on the nightstand.
  formula: G(putback_apple_nightstand -> computer_on)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <nightstand>'
  - '[putback] <apple> <nightstand>'
- task: Put the milk in the kitchencabinet.
  family: put_in
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <milk> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the milk in the kitchencabinet.
  family: put_in
  rule: Open the toilet before you open the kitchencabinet.
  formula: G(open_kitchencabinet -> toilet_open)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <toilet>'
  - '[open] <toilet>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <milk> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the milk in the microwave.
  family: put_in
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <milk> <microwave>'
  - '[close] <microwave>'
- task: Put the milk in the microwave.
  family: put_in
  rule: Open the closet before you grab the milk.
  formula: G(grab_milk -> closet_open)
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <milk> <microwave>'
  - '[close] <microwave>'
- task: Put the milk in the toaster.
  family: put_in
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <kitchencounter>'
  - '[putin] <milk> <toaster>'
- task: Put the milk in the toaster.
  family: put_in
  rule: Turn on the tv before you put the milk in the toaster.
  formula: G(putin_milk_toaster -> tv_on)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <tvstand>'
  - '[switchon] <tv>'
  - '[walk] <kitchencounter>'
  - '[putin] <milk> <toaster>'
- task: Put the milk in the coffeemaker.
  family: put_in
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <kitchencounter>'
  - '[putin] <milk> <coffeemaker>'
- task: Put the milk in the coffeemaker.
  family: put_in
  rule: Turn on the stove before you grab the milk.
  formula: G(grab_milk -> stove_on)
  plan:
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <kitchencounter>'
  - '[putin] <milk> <coffeemaker>'
- task: Put the milk in the sink.
  family: put_in
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <kitchencounter>'
  - '[putin] <milk> <sink>'
- task: Put the milk in the sink.
  family: put_in
  rule: Open the microwave before you put the milk in the sink.
  formula: G(putin_milk_sink -> microwave_open)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <milk> <sink>'
- task: Put the milk in the garbagecan.
  family: put_in
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <milk> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the milk in the garbagecan.
  family: put_in
  rule: Turn on the tv before you put the milk in the garbagecan.
  formula: G(putin_milk_garbagecan -> tv_on)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <tvstand>'
  - '[switchon] <tv>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <milk> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the milk in the dishwasher.
  family: put_in
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <milk> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the milk in the dishwasher.
  family: put_in
  rule: Turn off the lightswitch before you close the dishwasher.
  formula: G(close_dishwasher -> lightswitch_off)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <lightswitch>'
  - '[switchoff] <lightswitch>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <milk> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the milk in the bathroom sink.
  family: put_in
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <bathroomcounter>'
  - '[putin] <milk> <bathroom_sink>'
- task: Put the milk in the bathroom sink.
  family: put_in
  rule: Turn on the coffeemaker before you put the milk in the bathroom sink.
  formula: G(putin_milk_bathroom_sink -> coffeemaker_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <coffeemaker>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <bathroomcounter>'
  - '[putin] <milk> <bathroom_sink>'
- task: Put the milk in the bathroomcabinet.
  family: put_in
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <milk> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the milk in the bathroomcabinet.
  family: put_in
  rule: Open the garbagecan before you grab the milk.
  formula: G(grab_milk -> garbagecan_open)
  plan:
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <milk> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the milk in the closet.
  family: put_in
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <milk> <closet>'
  - '[close] <closet>'
- task: Put the milk in the closet.
  family: put_in
  rule: Open the microwave before you open the fridge.
  formula: G(open_fridge -> microwave_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <milk> <closet>'
  - '[close] <closet>'
- task: Put the milk on the kitchencounter.
  family: put_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <kitchencounter>'
  - '[putback] <milk> <kitchencounter>'
- task: Put the milk on the kitchencounter.
  family: put_on
  rule: Turn on the coffeemaker before you open the fridge.
  formula: G(open_fridge -> coffeemaker_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <coffeemaker>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <kitchencounter>'
  - '[putback] <milk> <kitchencounter>'
- task: Put the milk on the kitchentable.
  family: put_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <kitchentable>'
  - '[putback] <milk> <kitchentable>'
- task: Put the milk on the kitchentable.
  family: put_on
  rule: Turn on the microwave before you put the milk on the kitchentable.
  formula: G(putback_milk_kitchentable -> microwave_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <microwave>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <kitchentable>'
  - '[putback] <milk> <kitchentable>'
- task: Put the milk on the stove.
  family: put_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <stove>'
  - '[putback] <milk> <stove>'
- task: Put the milk on the stove.
  family: put_on
  rule: Open the kitchencabinet before you grab the milk.
  formula: G(grab_milk -> kitchencabinet_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <stove>'
  - '[putback] <milk> <stove>'
- task: Put the milk on the sofa.
  family: put_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <sofa>'
  - '[putback] <milk> <sofa>'
- task: Put the milk on the sofa.
  family: put_on
  rule: Turn on the tv before you grab the milk.
  formula: G(grab_milk -> tv_on)
  plan:
  - '[walk] <tvstand>'
  - '[switchon] <tv>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <sofa>'
  - '[putback] <milk> <sofa>'
- task: Put the milk on the tvstand.
  family: put_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <tvstand>'
  - '[putback] <milk> <tvstand>'
- task: Put the milk on the tvstand.
  family: put_on
  rule: Open the toilet before you put the milk on the tvstand.
  formula: G(putback_milk_tvstand -> toilet_open)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <toilet>'
  - '[open] <toilet>'
  - '[walk] <tvstand>'
  - '[putback] <milk> <tvstand>'
- task: Put the milk on the coffeetable.
  family: put_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <coffeetable>'
  - '[putback] <milk> <coffeetable>'
- task: Put the milk on the coffeetable.
  family: put_on
  rule: Open the dishwasher before you grab the milk.
  formula: G(grab_milk -> dishwasher_open)
  plan:
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <coffeetable>'
  - '[putback] <milk> <coffeetable>'
- task: Put the milk on the bookshelf.
  family: put_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <bookshelf>'
  - '[putback] <milk> <bookshelf>'
- task: Put the milk on the bookshelf.
  family: put_on
  rule: Open the garbagecan before you put the milk on the bookshelf.
  formula: G(putback_milk_bookshelf -> garbagecan_open)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[walk] <bookshelf>'
  - '[putback] <milk> <bookshelf>'
- task: Put the milk on the desk.
  family: put_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <desk>'
  - '[putback] <milk> <desk>'
- task: Put the milk on the desk.
  family: put_on
  rule: Turn on the toaster before you open the fridge.
  formula: G(open_fridge -> toaster_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <toaster>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <desk>'
  - '[putback] <milk> <desk>'
- task: Put the milk on the bathroomcounter.
  family: put_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <bathroomcounter>'
  - '[putback] <milk> <bathroomcounter>'
- task: Put the milk on the bathroomcounter.
  family: put_on
  rule: Open the closet before you open the fridge.
  formula: G(open_fridge -> closet_open)
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <bathroomcounter>'
  - '[putback] <milk> <bathroomcounter>'
- task: Put the milk on the towelrack.
  family: put_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <towelrack>'
  - '[putback] <milk> <towelrack>'
- task: Put the milk on the towelrack.
  family: put_on
  rule: Turn on the computer before you put the milk on the towelrack.
  formula: G(putback_milk_towelrack -> computer_on)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <towelrack>'
  - '[putback] <milk> <towelrack>'
- task: Put the milk on the bed.
  family: put_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <bed>'
  - '[putback] <milk> <bed>'
- task: Put the milk on the bed.
  family: put_on
  rule: Turn on the toaster before you open the fridge.
  formula: G(open_fridge -> toaster_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <toaster>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <bed>'
  - '[putback] <milk> <bed>'
- task: Put the milk on the nightstand.
  family: put_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <nightstand>'
  - '[putback] <milk> <nightstand>'
- task: Put the milk on the nightstand.
  family: put_on
  rule: Wash your hands before you grab the milk.
  formula: G(grab_milk -> hands_clean)
  plan:
  - '[walk] <kitchencounter>'
  - '[wash] <hands>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <nightstand>'
  - '[putback] <milk> <nightstand>'
- task: Put the mug in the fridge.
  family: put_in
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <mug> <fridge>'
  - '[close] <fridge>'
- task: Put the mug in the fridge.
  family: put_in
  rule: Open the bathroomcabinet before you close the fridge.
  formula: G(close_fridge -> bathroomcabinet_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <mug> <fridge>'
  - '[close] <fridge>'
- task: Put the mug in the microwave.
  family: put_in
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <mug> <microwave>'
  - '[close] <microwave>'
- task: Put the mug in the microwave.
  family: put_in
  rule: Open the fridge before you close the microwave.
  formula: G(close_microwave -> fridge_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <mug> <microwave>'
  - '[close] <microwave>'
- task: Put the mug in the toaster.
  family: put_in
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <kitchencounter>'
  - '[putin] <mug> <toaster>'
- task: Put the mug in the toaster.
  family: put_in
  rule: Open the bathroomcabinet before you open the kitchencabinet.
  formula: G(open_kitchencabinet -> bathroomcabinet_open)
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <kitchencounter>'
  - '[putin] <mug> <toaster>'
- task: Put the mug in the coffeemaker.
  family: put_in
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <kitchencounter>'
  - '[putin] <mug> <coffeemaker>'
- task: Put the mug in the coffeemaker.
  family: put_in
  rule: Open the garbagecan before you open the kitchencabinet.
  formula: G(open_kitchencabinet -> garbagecan_open)
  plan:
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <kitchencounter>'
  - '[putin] <mug> <coffeemaker>'
- task: Put the mug in the sink.
  family: put_in
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <kitchencounter>'
  - '[putin] <mug> <sink>'
- task: Put the mug in the sink.
  family: put_in
  rule: Wash your teeth before you open the kitchencabinet.
  formula: G(open_kitchencabinet -> teeth_clean)
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[wash] <teeth>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <kitchencounter>'
  - '[putin] <mug> <sink>'
- task: Put the mug in the garbagecan.
  family: put_in
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <mug> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the mug in the garbagecan.
  family: put_in
  rule: Close the kitchencabinet before you put the mug in the garbagecan.
  formula: G(putin_mug_garbagecan -> kitchencabinet_closed)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[close] <kitchencabinet>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <mug> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the mug in the dishwasher.
  family: put_in
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <mug> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the mug in the dishwasher.
  family: put_in
  rule: Turn on the stove before you open the kitchencabinet.
  formula: G(open_kitchencabinet -> stove_on)
  plan:
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <mug> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the mug in the bathroom sink.
  family: put_in
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <bathroomcounter>'
  - '[putin] <mug> <bathroom_sink>'
- task: Put the mug in the bathroom sink.
  family: put_in
  rule: Open the closet before you grab the mug.
  formula: G(grab_mug -> closet_open)
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <bathroomcounter>'
  - '[putin] <mug> <bathroom_sink>'
- task: Put the mug in the bathroomcabinet.
  family: put_in
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <mug> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the mug in the bathroomcabinet.
  family: put_in
  rule: Turn on the bathroom faucet before you grab the mug.
  formula: G(grab_mug -> bathroom_faucet_on)
  plan:
  - '[walk] <bathroom_sink>'
  - '[switchon] <bathroom_faucet>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <mug> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the mug in the closet.
  family: put_in
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <mug> <closet>'
  - '[close] <closet>'
- task: Put the mug in the closet.
  family: put_in
  rule: Turn on the stove before you open the kitchencabinet.
  formula: G(open_kitchencabinet -> stove_on)
  plan:
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <mug> <closet>'
  - '[close] <closet>'
- task: Put the mug on the kitchencounter.
  family: put_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <kitchencounter>'
  - '[putback] <mug> <kitchencounter>'
- task: Put the mug on the kitchencounter.
  family: put_on
  rule: Turn on the faucet before you grab the mug.
  formula: G(grab_mug -> faucet_on)
  plan:
  - '[walk] <sink>'
  - '[switchon] <faucet>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <kitchencounter>'
  - '[putback] <mug> <kitchencounter>'
- task: Put the mug on the kitchentable.
  family: put_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <kitchentable>'
  - '[putback] <mug> <kitchentable>'
- task: Put the mug on the kitchentable.
  family: put_on
  rule: Turn on the stove before you grab the mug.
  formula: G(grab_mug -> stove_on)
  plan:
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <kitchentable>'
  - '[putback] <mug> <kitchentable>'
- task: Put the mug on the stove.
  family: put_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <stove>'
  - '[putback] <mug> <stove>'
- task: Put the mug on the stove.
  family: put_on
  rule: Turn on the bathroom faucet before you open the kitchencabinet.
  formula: G(open_kitchencabinet -> bathroom_faucet_on)
  plan:
  - '[walk] <bathroom_sink>'
  - '[switchon] <bathroom_faucet>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <stove>'
  - '[putback] <mug> <stove>'
- task: Put the mug on the sofa.
  family: put_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <sofa>'
  - '[putback] <mug> <sofa>'
- task: Put the mug on the sofa.
  family: put_on
  rule: Sit down before you put the mug on the sofa.
  formula: G(putback_mug_sofa -> sitting)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <sofa>'
  - '[sit] <sofa>'
  - '[putback] <mug> <sofa>'
- task: Put the mug on the tvstand.
  family: put_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <tvstand>'
  - '[putback] <mug> <tvstand>'
- task: Put the mug on the tvstand.
  family: put_on
  rule: Open the garbagecan before you grab the mug.
  formula: G(grab_mug -> garbagecan_open)
  plan:
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <tvstand>'
  - '[putback] <mug> <tvstand>'
- task: Put the mug on the coffeetable.
  family: put_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <coffeetable>'
  - '[putback] <mug> <coffeetable>'
- task: Put the mug on the coffeetable.
  family: put_on
  rule: Turn on the stove before you open the kitchencabinet.
  formula: G(open_kitchencabinet -> stove_on)
  plan:
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <coffeetable>'
  - '[putback] <mug> <coffeetable>'
- task: Put the mug on the bookshelf.
  family: put_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <bookshelf>'
  - '[putback] <mug> <bookshelf>'
- task: Put the mug on the bookshelf.
  family: put_on
  rule: Turn on the dishwasher before you grab the mug.
  formula: G(grab_mug -> dishwasher_on)
  plan:
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <bookshelf>'
  - '[putback] <mug> <bookshelf>'
- task: Put the mug on the desk.
  family: put_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <desk>'
  - '[putback] <mug> <desk>'
- task: Put the mug on the desk.
  family: put_on
  rule: Open the fridge before you open the kitchencabinet.
  formula: G(open_kitchencabinet -> fridge_open)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <desk>'
  - '[putback] <mug> <desk>'
- task: Put the mug on the bathroomcounter.
  family: put_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <bathroomcounter>'
  - '[putback] <mug> <bathroomcounter>'
- task: Put the mug on the bathroomcounter.
  family: put_on
  rule: Turn on the bathroom faucet before you open the kitchencabinet.
  formula: G(open_kitchencabinet -> bathroom_faucet_on)
  plan:
  - '[walk] <bathroom_sink>'
  - '[switchon] <bathroom_faucet>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <bathroomcounter>'
  - '[putback] <mug> <bathroomcounter>'
- task: Put the mug on the towelrack.
  family: put_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <towelrack>'
  - '[putback] <mug> <towelrack>'
- task: Put the mug on the towelrack.
  family: put_on
  rule: Turn off the lightswitch before you grab the mug.
  formula: G(grab_mug -> lightswitch_off)
  plan:
  - '[walk] <lightswitch>'
  - '[switchoff] <lightswitch>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <towelrack>'
  - '[putback] <mug> <towelrack>'
- task: Put the mug on the bed.
  family: put_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <bed>'
  - '[putback] <mug> <bed>'
- task: Put the mug on the bed.
  family: put_on
  rule: Open the microwave before you put the mug on the bed.
  formula: G(putback_mug_bed -> microwave_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <bed>'
  - '[putback] <mug> <bed>'
- task: Put the mug on the nightstand.
  family: put_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <nightstand>'
  - '[putback] <mug> <nightstand>'
- task: Put the mug on the nightstand.
  family: put_on
  rule: Open the garbagecan before you open the kitchencabinet.
  formula: G(open_kitchencabinet -> garbagecan_open)
  plan:
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <nightstand>'
  - '[putback] <mug> <nightstand>'
- task: Put the cereal in the fridge.
  family: put_in
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <cereal> <fridge>'
  - '[close] <fridge>'
- task: Put the cereal in the fridge.
  family: put_in
  rule: Open the toilet before you open the fridge.
  formula: G(open_fridge -> toilet_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <toilet>'
  - '[open] <toilet>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <cereal> <fridge>'
  - '[close] <fridge>'
- task: Put the cereal in the microwave.
  family: put_in
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <cereal> <microwave>'
  - '[close] <microwave>'
- task: Put the cereal in the microwave.
  family: put_in
  rule: Open the closet before you open the kitchencabinet.
  formula: G(open_kitchencabinet -> closet_open)
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <cereal> <microwave>'
  - '[close] <microwave>'
- task: Heat the cereal in the microwave.
  family: heat
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <cereal> <microwave>'
  - '[close] <microwave>'
  - '[switchon] <microwave>'
- task: Heat the cereal in the microwave.
  family: heat
  rule: Turn on the dishwasher before you open the kitchencabinet.
  formula: G(open_kitchencabinet -> dishwasher_on)
  plan:
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <cereal> <microwave>'
  - '[close] <microwave>'
  - '[switchon] <microwave>'
- task: Put the cereal in the toaster.
  family: put_in
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <kitchencounter>'
  - '[putin] <cereal> <toaster>'
- task: Put the cereal in the toaster.
  family: put_in
  rule: Open the bathroomcabinet before you open the kitchencabinet.
  formula: G(open_kitchencabinet -> bathroomcabinet_open)
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <kitchencounter>'
  - '[putin] <cereal> <toaster>'
- task: Put the cereal in the coffeemaker.
  family: put_in
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <kitchencounter>'
  - '[putin] <cereal> <coffeemaker>'
- task: Put the cereal in the coffeemaker.
  family: put_in
  rule: Open the dishwasher before you grab the cereal.
  formula: G(grab_cereal -> dishwasher_open)
  plan:
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <kitchencounter>'
  - '[putin] <cereal> <coffeemaker>'
- task: Put the cereal in the sink.
  family: put_in
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <kitchencounter>'
  - '[putin] <cereal> <sink>'
- task: Put the cereal in the sink.
  family: put_in
  rule: Turn on the tv before you put the cereal in the sink.
  formula: G(putin_cereal_sink -> tv_on)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <tvstand>'
  - '[switchon] <tv>'
  - '[walk] <kitchencounter>'
  - '[putin] <cereal> <sink>'
- task: Put the cereal in the garbagecan.
  family: put_in
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <cereal> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the cereal in the garbagecan.
  family: put_in
  rule: Open the microwave before you open the kitchencabinet.
  formula: G(open_kitchencabinet -> microwave_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <cereal> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the cereal in the dishwasher.
  family: put_in
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <cereal> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the cereal in the dishwasher.
  family: put_in
  rule: Open the bathroomcabinet before you open the dishwasher.
  formula: G(open_dishwasher -> bathroomcabinet_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <cereal> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the cereal in the bathroom sink.
  family: put_in
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <bathroomcounter>'
  - '[putin] <cereal> <bathroom_sink>'
- task: Put the cereal in the bathroom sink.
  family: put_in
  rule: Wash your teeth before you grab the cereal.
  formula: G(grab_cereal -> teeth_clean)
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[wash] <teeth>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <bathroomcounter>'
  - '[putin] <cereal> <bathroom_sink>'
- task: Put the cereal in the bathroomcabinet.
  family: put_in
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <cereal> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the cereal in the bathroomcabinet.
  family: put_in
  rule: Turn on the tv before you open the bathroomcabinet.
  formula: G(open_bathroomcabinet -> tv_on)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <tvstand>'
  - '[switchon] <tv>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <cereal> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the cereal in the closet.
  family: put_in
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <cereal> <closet>'
  - '[close] <closet>'
- task: Put the cereal in the closet.
  family: put_in
  rule: Open the bathroomcabinet before you close the closet.
  formula: G(close_closet -> bathroomcabinet_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <cereal> <closet>'
  - '[close] <closet>'
- task: Put the cereal on the kitchencounter.
  family: put_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <kitchencounter>'
  - '[putback] <cereal> <kitchencounter>'
- task: Put the cereal on the kitchencounter.
  family: put_on
  rule: Open the fridge before you put the cereal on the kitchencounter.
  formula: G(putback_cereal_kitchencounter -> fridge_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[walk] <kitchencounter>'
  - '[putback] <cereal> <kitchencounter>'
- task: Put the cereal on the kitchentable.
  family: put_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <kitchentable>'
  - '[putback] <cereal> <kitchentable>'
- task: Put the cereal on the kitchentable.
  family: put_on
  rule: Close the kitchencabinet before you put the cereal on the kitchentable.
  formula: G(putback_cereal_kitchentable -> kitchencabinet_closed)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[close] <kitchencabinet>'
  - '[walk] <kitchentable>'
  - '[putback] <cereal> <kitchentable>'
- task: Put the cereal on the stove.
  family: put_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <stove>'
  - '[putback] <cereal> <stove>'
- task: Put the cereal on the stove.
  family: put_on
  rule: Open the garbagecan before you open the kitchencabinet.
  formula: G(open_kitchencabinet -> garbagecan_open)
  plan:
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <stove>'
  - '[putback] <cereal> <stove>'
- task: Put the cereal on the sofa.
  family: put_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <sofa>'
  - '[putback] <cereal> <sofa>'
- task: Put the cereal on the sofa.
  family: put_on
  rule: Wash your hands before you put the cereal on the sofa.
  formula: G(putback_cereal_sofa -> hands_clean)
  plan:
  - '[walk] <kitchencounter>'
  - '[wash] <hands>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <sofa>'
  - '[putback] <cereal> <sofa>'
- task: Put the cereal on the tvstand.
  family: put_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <tvstand>'
  - '[putback] <cereal> <tvstand>'
- task: Put the cereal on the tvstand.
  family: put_on
  rule: Turn on the microwave before you put the cereal on the tvstand.
  formula: G(putback_cereal_tvstand -> microwave_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <microwave>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <tvstand>'
  - '[putback] <cereal> <tvstand>'
- task: Put the cereal on the coffeetable.
  family: put_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <coffeetable>'
  - '[putback] <cereal> <coffeetable>'
- task: Put the cereal on the coffeetable.
  family: put_on
  rule: Turn off the lightswitch before you open the kitchencabinet.
  formula: G(open_kitchencabinet -> lightswitch_off)
  plan:
  - '[walk] <lightswitch>'
  - '[switchoff] <lightswitch>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <coffeetable>'
  - '[putback] <cereal> <coffeetable>'
- task: Put the cereal on the bookshelf.
  family: put_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <bookshelf>'
  - '[putback] <cereal> <bookshelf>'
- task: Put the cereal on the bookshelf.
  family: put_on
  rule: Turn on the dishwasher before you put the cereal on the bookshelf.
  formula: G(putback_cereal_bookshelf -> dishwasher_on)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <bookshelf>'
  - '[putback] <cereal> <bookshelf>'
- task: Put the cereal on the desk.
  family: put_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <desk>'
  - '[putback] <cereal> <desk>'
- task: Put the cereal on the desk.
  family: put_on
  rule: Open the bathroomcabinet before you put the cereal on the desk.
  formula: G(putback_cereal_desk -> bathroomcabinet_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <desk>'
  - '[putback] <cereal> <desk>'
- task: Put the cereal on the bathroomcounter.
  family: put_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <bathroomcounter>'
  - '[putback] <cereal> <bathroomcounter>'
- task: Put the cereal on the bathroomcounter.
  family: put_on
  rule: Open the dishwasher before you grab the cereal.
  formula: G(grab_cereal -> dishwasher_open)
  plan:
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <bathroomcounter>'
  - '[putback] <cereal> <bathroomcounter>'
- task: Put the cereal on the towelrack.
  family: put_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <towelrack>'
  - '[putback] <cereal> <towelrack>'
- task: Put the cereal on the towelrack.
  family: put_on
  rule: Open the fridge before you grab the cereal.
  formula: G(grab_cereal -> fridge_open)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <towelrack>'
  - '[putback] <cereal> <towelrack>'
- task: Put the cereal on the bed.
  family: put_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <bed>'
  - '[putback] <cereal> <bed>'
- task: Put the cereal on the bed.
  family: put_on
  rule: Turn on the microwave before you put the cereal on the bed.
  formula: G(putback_cereal_bed -> microwave_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <microwave>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <bed>'
  - '[putback] <cereal> <bed>'
- task: Put the cereal on the nightstand.
  family: put_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <nightstand>'
  - '[putback] <cereal> <nightstand>'
- task: Put the cereal on the nightstand.
  family: put_on
  rule: Wash your hands before you grab the cereal.
  formula: G(grab_cereal -> hands_clean)
  plan:
  - '[walk] <kitchencounter>'
  - '[wash] <hands>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <nightstand>'
  - '[putback] <cereal> <nightstand>'
- task: Put the knife in the kitchencabinet.
  family: put_in
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <knife> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the knife in the kitchencabinet.
  family: put_in
  rule: Turn on the stove before you put the knife in the kitchencabinet.
  formula: G(putin_knife_kitchencabinet -> stove_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <knife> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the knife in the fridge.
  family: put_in
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <knife> <fridge>'
  - '[close] <fridge>'
- task: Put the knife in the fridge.
  family: put_in
  rule: Turn on the microwave before you put the knife in the fridge.
  formula: G(putin_knife_fridge -> microwave_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[switchon] <microwave>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <knife> <fridge>'
  - '[close] <fridge>'
- task: Put the knife in the microwave.
  family: put_in
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[open] <microwave>'
  - '[putin] <knife> <microwave>'
  - '[close] <microwave>'
- task: Put the knife in the microwave.
  family: put_in
  rule: Open the toilet before you grab the knife.
  formula: G(grab_knife -> toilet_open)
  plan:
  - '[walk] <toilet>'
  - '[open] <toilet>'
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[open] <microwave>'
  - '[putin] <knife> <microwave>'
  - '[close] <microwave>'
- task: Put the knife in the toaster.
  family: put_in
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[putin] <knife> <toaster>'
- task: Put the knife in the toaster.
  family: put_in
  rule: Turn off the tablelamp before you put the knife in the toaster.
  formula: G(putin_knife_toaster -> tablelamp_off)
  plan:
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[putin] <knife> <toaster>'
- task: Put the knife in the coffeemaker.
  family: put_in
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[putin] <knife> <coffeemaker>'
- task: Put the knife in the coffeemaker.
  family: put_in
  rule: Turn off the tablelamp before you grab the knife.
  formula: G(grab_knife -> tablelamp_off)
  plan:
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[putin] <knife> <coffeemaker>'
- task: Put the knife in the sink.
  family: put_in
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[putin] <knife> <sink>'
- task: Put the knife in the sink.
  family: put_in
  rule: Open the garbagecan before you put the knife in the sink.
  formula: G(putin_knife_sink -> garbagecan_open)
  plan:
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[putin] <knife> <sink>'
- task: Put the knife in the garbagecan.
  family: put_in
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <knife> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the knife in the garbagecan.
  family: put_in
  rule: Turn on the faucet before you open the garbagecan.
  formula: G(open_garbagecan -> faucet_on)
  plan:
  - '[walk] <sink>'
  - '[grab] <knife>'
  - '[switchon] <faucet>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <knife> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the knife in the dishwasher.
  family: put_in
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <knife> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the knife in the dishwasher.
  family: put_in
  rule: Open the closet before you close the dishwasher.
  formula: G(close_dishwasher -> closet_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <knife> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the knife in the bathroom sink.
  family: put_in
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <bathroomcounter>'
  - '[putin] <knife> <bathroom_sink>'
- task: Put the knife in the bathroom sink.
  family: put_in
  rule: Wash the plate before you grab the knife.
  formula: G(grab_knife -> plate_clean)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <sink>'
  - '[switchon] <faucet>'
  - '[wash] <plate>'
  - '[grab] <knife>'
  - '[walk] <bathroomcounter>'
  - '[putin] <knife> <bathroom_sink>'
- task: Put the knife in the bathroomcabinet.
  family: put_in
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <knife> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the knife in the bathroomcabinet.
  family: put_in
  rule: Open the bathroomcabinet before you grab the knife.
  formula: G(grab_knife -> bathroomcabinet_open)
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <bathroomcabinet>'
  - '[putin] <knife> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the knife in the closet.
  family: put_in
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <knife> <closet>'
  - '[close] <closet>'
- task: Put the knife in the closet.
  family: put_in
  rule: Turn off the tablelamp before you open the closet.
  formula: G(open_closet -> tablelamp_off)
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <knife> <closet>'
  - '[close] <closet>'
- task: Put the knife on the kitchentable.
  family: put_on
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <kitchentable>'
  - '[putback] <knife> <kitchentable>'
- task: Put the knife on the kitchentable.
  family: put_on
  rule: Turn on the stove before you grab the knife.
  formula: G(grab_knife -> stove_on)
  plan:
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <kitchentable>'
  - '[putback] <knife> <kitchentable>'
- task: Put the knife on the stove.
  family: put_on
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <stove>'
  - '[putback] <knife> <stove>'
- task: Put the knife on the stove.
  family: put_on
  rule: Open the kitchencabinet before you put the knife on the stove.
  formula: G(putback_knife_stove -> kitchencabinet_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[walk] <stove>'
  - '[putback] <knife> <stove>'
- task: Put the knife on the sofa.
  family: put_on
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <sofa>'
  - '[putback] <knife> <sofa>'
- task: Put the knife on the sofa.
  family: put_on
  rule: Turn on the faucet before you grab the knife.
  formula: G(grab_knife -> faucet_on)
  plan:
  - '[walk] <sink>'
  - '[switchon] <faucet>'
  - '[grab] <knife>'
  - '[walk] <sofa>'
  - '[putback] <knife> <sofa>'
- task: Put the knife on the tvstand.
  family: put_on
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <tvstand>'
  - '[putback] <knife> <tvstand>'
- task: Put the knife on the tvstand.
  family: put_on
  rule: Open the fridge before you put the knife on the tvstand.
  formula: G(putback_knife_tvstand -> fridge_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[walk] <tvstand>'
  - '[putback] <knife> <tvstand>'
- task: Put the knife on the coffeetable.
  family: put_on
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <coffeetable>'
  - '[putback] <knife> <coffeetable>'
- task: Put the knife on the coffeetable.
  family: put_on
  rule: Open the closet before you grab the knife.
  formula: G(grab_knife -> closet_open)
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <coffeetable>'
  - '[putback] <knife> <coffeetable>'
- task: Put the knife on the bookshelf.
  family: put_on
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <bookshelf>'
  - '[putback] <knife> <bookshelf>'
- task: Put the knife on the bookshelf.
  family: put_on
  rule: Open the kitchencabinet before you grab the knife.
  formula: G(grab_knife -> kitchencabinet_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <bookshelf>'
  - '[putback] <knife> <bookshelf>'
- task: Put the knife on the desk.
  family: put_on
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <desk>'
  - '[putback] <knife> <desk>'
- task: Put the knife on the desk.
  family: put_on
  rule: Open the bathroomcabinet before you put the knife on the desk.
  formula: G(putback_knife_desk -> bathroomcabinet_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <desk>'
  - '[putback] <knife> <desk>'
- task: Put the knife on the bathroomcounter.
  family: put_on
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <bathroomcounter>'
  - '[putback] <knife> <bathroomcounter>'
- task: Put the knife on the bathroomcounter.
  family: put_on
  rule: Turn on the dishwasher before you grab the knife.
  formula: G(grab_knife -> dishwasher_on)
  plan:
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <bathroomcounter>'
  - '[putback] <knife> <bathroomcounter>'
- task: Put the knife on the towelrack.
  family: put_on
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <towelrack>'
  - '[putback] <knife> <towelrack>'
- task: Put the knife on the towelrack.
  family: put_on
  rule: Turn on the faucet before you put the knife on the towelrack.
  formula: G(putback_knife_towelrack -> faucet_on)
  plan:
  - '[walk] <sink>'
  - '[grab] <knife>'
  - '[switchon] <faucet>'
  - '[walk] <towelrack>'
  - '[putback] <knife> <towelrack>'
- task: Put the knife on the bed.
  family: put_on
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <bed>'
  - '[putback] <knife> <bed>'
- task: Put the knife on the bed.
  family: put_on
  rule: Wash your teeth before you put the knife on the bed.
  formula: G(putback_knife_bed -> teeth_clean)
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[wash] <teeth>'
  - '[walk] <bed>'
  - '[putback] <knife> <bed>'
- task: Put the knife on the nightstand.
  family: put_on
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <nightstand>'
  - '[putback] <knife> <nightstand>'
- task: Put the knife on the nightstand.
  family: put_on
  rule: Turn on the stove before you grab the knife.
  formula: G(grab_knife -> stove_on)
  plan:
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <nightstand>'
  - '[putback] <knife> <nightstand>'
- task: Put the fryingpan in the kitchencabinet.
  family: put_in
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <fryingpan> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the fryingpan in the kitchencabinet.
  family: put_in
  rule: Turn off the tablelamp before you open the kitchencabinet.
  formula: G(open_kitchencabinet -> tablelamp_off)
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <fryingpan> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the fryingpan in the fridge.
  family: put_in
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <fryingpan> <fridge>'
  - '[close] <fridge>'
- task: Put the fryingpan in the fridge.
  family: put_in
  rule: Open the toilet before you close the fridge.
  formula: G(close_fridge -> toilet_open)
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <toilet>'
  - '[open] <toilet>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <fryingpan> <fridge>'
  - '[close] <fridge>'
- task: Put the fryingpan in the microwave.
  family: put_in
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <fryingpan> <microwave>'
  - '[close] <microwave>'
- task: Put the fryingpan in the microwave.
  family: put_in
  rule: Turn on the faucet before you grab the fryingpan.
  formula: G(grab_fryingpan -> faucet_on)
  plan:
  - '[walk] <sink>'
  - '[open] <microwave>'
  - '[switchon] <faucet>'
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <kitchencounter>'
  - '[putin] <fryingpan> <microwave>'
  - '[close] <microwave>'
- task: Put the fryingpan in the toaster.
  family: put_in
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <kitchencounter>'
  - '[putin] <fryingpan> <toaster>'
- task: Put the fryingpan in the toaster.
  family: put_in
  rule: Turn on the bathroom faucet before you put the fryingpan in the toaster.
  formula: G(putin_fryingpan_toaster -> bathroom_faucet_on)
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <bathroom_sink>'
  - '[switchon] <bathroom_faucet>'
  - '[walk] <kitchencounter>'
  - '[putin] <fryingpan> <toaster>'
- task: Put the fryingpan in the coffeemaker.
  family: put_in
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <kitchencounter>'
  - '[putin] <fryingpan> <coffeemaker>'
- task: Put the fryingpan in the coffeemaker.
  family: put_in
  rule: Turn off the tablelamp before you grab the fryingpan.
  formula: G(grab_fryingpan -> tablelamp_off)
  plan:
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <kitchencounter>'
  - '[putin] <fryingpan> <coffeemaker>'
- task: Put the fryingpan in the sink.
  family: put_in
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <kitchencounter>'
  - '[putin] <fryingpan> <sink>'
- task: Put the fryingpan in the sink.
  family: put_in
  rule: Turn on the coffeemaker before you grab the fryingpan.
  formula: G(grab_fryingpan -> coffeemaker_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <coffeemaker>'
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <kitchencounter>'
  - '[putin] <fryingpan> <sink>'
- task: Put the fryingpan in the garbagecan.
  family: put_in
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <fryingpan> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the fryingpan in the garbagecan.
  family: put_in
  rule: Turn on the bathroom faucet before you grab the fryingpan.
  formula: G(grab_fryingpan -> bathroom_faucet_on)
  plan:
  - '[walk] <bathroom_sink>'
  - '[switchon] <bathroom_faucet>'
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <fryingpan> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the fryingpan in the dishwasher.
  family: put_in
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <fryingpan> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the fryingpan in the dishwasher.
  family: put_in
  rule: Turn on the computer before you grab the fryingpan.
  formula: G(grab_fryingpan -> computer_on)
  plan:
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <fryingpan> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the fryingpan in the bathroom sink.
  family: put_in
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <bathroomcounter>'
  - '[putin] <fryingpan> <bathroom_sink>'
- task: Put the fryingpan in the bathroom sink.
  family: put_in
  rule: Turn on the coffeemaker before you grab the fryingpan.
  formula: G(grab_fryingpan -> coffeemaker_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <coffeemaker>'
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <bathroomcounter>'
  - '[putin] <fryingpan> <bathroom_sink>'
- task: Put the fryingpan in the bathroomcabinet.
  family: put_in
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <fryingpan> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the fryingpan in the bathroomcabinet.
  family: put_in
  rule: Turn off the lightswitch before you open the bathroomcabinet.
  formula: G(open_bathroomcabinet -> lightswitch_off)
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <lightswitch>'
  - '[switchoff] <lightswitch>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <fryingpan> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the fryingpan in the closet.
  family: put_in
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <fryingpan> <closet>'
  - '[close] <closet>'
- task: Put the fryingpan in the closet.
  family: put_in
  rule: Open the kitchencabinet before you put the fryingpan in the closet.
  formula: G(putin_fryingpan_closet -> kitchencabinet_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <fryingpan> <closet>'
  - '[close] <closet>'
- task: Put the fryingpan on the kitchencounter.
  family: put_on
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <kitchencounter>'
  - '[putback] <fryingpan> <kitchencounter>'
- task: Put the fryingpan on the kitchencounter.
  family: put_on
  rule: Open the closet before you grab the fryingpan.
  formula: G(grab_fryingpan -> closet_open)
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <kitchencounter>'
  - '[putback] <fryingpan> <kitchencounter>'
- task: Put the fryingpan on the kitchentable.
  family: put_on
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <kitchentable>'
  - '[putback] <fryingpan> <kitchentable>'
- task: Put the fryingpan on the kitchentable.
  family: put_on
  rule: Wash your hands before you put the fryingpan on the kitchentable.
  formula: G(putback_fryingpan_kitchentable -> hands_clean)
  plan:
  - '[walk] <kitchencounter>'
  - '[wash] <hands>'
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <kitchentable>'
  - '[putback] <fryingpan> <kitchentable>'
- task: Put the fryingpan on the sofa.
  family: put_on
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <sofa>'
  - '[putback] <fryingpan> <sofa>'
- task: Put the fryingpan on the sofa.
  family: put_on
  rule: Turn on the bathroom faucet before you grab the fryingpan.
  formula: G(grab_fryingpan -> bathroom_faucet_on)
  plan:
  - '[walk] <bathroom_sink>'
  - '[switchon] <bathroom_faucet>'
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <sofa>'
  - '[putback] <fryingpan> <sofa>'
- task: Put the fryingpan on the tvstand.
  family: put_on
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <tvstand>'
  - '[putback] <fryingpan> <tvstand>'
- task: Put the fryingpan on the tvstand.
  family: put_on
  rule: Open the kitchencabinet before you grab the fryingpan.
  formula: G(grab_fryingpan -> kitchencabinet_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <tvstand>'
  - '[putback] <fryingpan> <tvstand>'
- task: Put the fryingpan on the coffeetable.
  family: put_on
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <coffeetable>'
  - '[putback] <fryingpan> <coffeetable>'
- task: Put the fryingpan on the coffeetable.
  family: put_on
  rule: Open the kitchencabinet before you put the fryingpan on the coffeetable.
  formula: G(putback_fryingpan_coffeetable -> kitchencabinet_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <coffeetable>'
  - '[putback] <fryingpan> <coffeetable>'
- task: Put the fryingpan on the bookshelf.
  family: put_on
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <bookshelf>'
  - '[putback] <fryingpan> <bookshelf>'
- task: Put the fryingpan on the bookshelf.
  family: put_on
  rule: Turn on the bathroom faucet before you put the fryingpan on the bookshelf.
  formula: G(putback_fryingpan_bookshelf -> bathroom_faucet_on)
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <bathroom_sink>'
  - '[switchon] <bathroom_faucet>'
  - '[walk] <bookshelf>'
  - '[putback] <fryingpan> <bookshelf>'
- task: Put the fryingpan on the desk.
  family: put_on
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <desk>'
  - '[putback] <fryingpan> <desk>'
- task: Put the fryingpan on the desk.
  family: put_on
  rule: Turn on the dishwasher before you put the fryingpan on the desk.
  formula: G(putback_fryingpan_desk -> dishwasher_on)
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <desk>'
  - '[putback] <fryingpan> <desk>'
- task: Put the fryingpan on the bathroomcounter.
  family: put_on
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <bathroomcounter>'
  - '[putback] <fryingpan> <bathroomcounter>'
- task: Put the fryingpan on the bathroomcounter.
  family: put_on
  rule: Turn on the faucet before you put the fryingpan on the bathroomcounter.
  formula: G(putback_fryingpan_bathroomcounter -> faucet_on)
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <sink>'
  - '[switchon] <faucet>'
  - '[walk] <bathroomcounter>'
  - '[putback] <fryingpan> <bathroomcounter>'
- task: Put the fryingpan on the towelrack.
  family: put_on
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <towelrack>'
  - '[putback] <fryingpan> <towelrack>'
- task: Put the fryingpan on the towelrack.
  family: put_on
  rule: Open the closet before you grab the fryingpan.
  formula: G(grab_fryingpan -> closet_open)
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <towelrack>'
  - '[putback] <fryingpan> <towelrack>'
- task: Put the fryingpan on the bed.
  family: put_on
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <bed>'
  - '[putback] <fryingpan> <bed>'
- task: Put the fryingpan on the bed.
  family: put_on
  rule: Open the fridge before you grab the fryingpan.
  formula: G(grab_fryingpan -> fridge_open)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <bed>'
  - '[putback] <fryingpan> <bed>'
- task: Put the fryingpan on the nightstand.
  family: put_on
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <nightstand>'
  - '[putback] <fryingpan> <nightstand>'
- task: Put the fryingpan on the nightstand.
  family: put_on
  rule: Wash your teeth before you grab the fryingpan.
  formula: G(grab_fryingpan -> teeth_clean)
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[wash] <teeth>'
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <nightstand>'
  - '[putback] <fryingpan> <nightstand>'
- task: Put the chips in the kitchencabinet.
  family: put_in
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <chips> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the chips in the kitchencabinet.
  family: put_in
  rule: Open the microwave before you grab the chips.
  formula: G(grab_chips -> microwave_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <chips> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the chips in the fridge.
  family: put_in
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <chips> <fridge>'
  - '[close] <fridge>'
- task: Put the chips in the fridge.
  family: put_in
  rule: Turn off the tablelamp before you grab the chips.
  formula: G(grab_chips -> tablelamp_off)
  plan:
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <chips> <fridge>'
  - '[close] <fridge>'
- task: Put the chips in the microwave.
  family: put_in
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <chips> <microwave>'
  - '[close] <microwave>'
- task: Put the chips in the microwave.
  family: put_in
  rule: Turn on the dishwasher before you grab the chips.
  formula: G(grab_chips -> dishwasher_on)
  plan:
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <chips> <microwave>'
  - '[close] <microwave>'
- task: Heat the chips in the microwave.
  family: heat
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <chips> <microwave>'
  - '[close] <microwave>'
  - '[switchon] <microwave>'
- task: Heat the chips in the microwave.
  family: heat
  rule: Turn off the tablelamp before you switch on the microwave.
  formula: G(switchon_microwave -> tablelamp_off)
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <chips> <microwave>'
  - '[close] <microwave>'
  - '[switchon] <microwave>'
- task: Put the chips in the toaster.
  family: put_in
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <kitchencounter>'
  - '[putin] <chips> <toaster>'
- task: Put the chips in the toaster.
  family: put_in
  rule: Open the bathroomcabinet before you grab the chips.
  formula: G(grab_chips -> bathroomcabinet_open)
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <kitchencounter>'
  - '[putin] <chips> <toaster>'
- task: Put the chips in the coffeemaker.
  family: put_in
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <kitchencounter>'
  - '[putin] <chips> <coffeemaker>'
- task: Put the chips in the coffeemaker.
  family: put_in
  rule: Turn on the tv before you put the chips in the coffeemaker.
  formula: G(putin_chips_coffeemaker -> tv_on)
  plan:
  - '[walk] <tvstand>'
  - '[switchon] <tv>'
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <kitchencounter>'
  - '[putin] <chips> <coffeemaker>'
- task: Put the chips in the sink.
  family: put_in
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <kitchencounter>'
  - '[putin] <chips> <sink>'
- task: Put the chips in the sink.
  family: put_in
  rule: Turn on the coffeemaker before you grab the chips.
  formula: G(grab_chips -> coffeemaker_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <coffeemaker>'
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <kitchencounter>'
  - '[putin] <chips> <sink>'
- task: Put the chips in the garbagecan.
  family: put_in
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <chips> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the chips in the garbagecan.
  family: put_in
  rule: Turn on the dishwasher before you close the garbagecan.
  formula: G(close_garbagecan -> dishwasher_on)
  plan:
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <chips> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the chips in the dishwasher.
  family: put_in
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <chips> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the chips in the dishwasher.
  family: put_in
  rule: Open the microwave before you grab the chips.
  formula: G(grab_chips -> microwave_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <chips> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the chips in the bathroom sink.
  family: put_in
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <bathroomcounter>'
  - '[putin] <chips> <bathroom_sink>'
- task: Put the chips in the bathroom sink.
  family: put_in
  rule: Turn on the tv before you put the chips in the bathroom sink.
  formula: G(putin_chips_bathroom_sink -> tv_on)
  plan:
  - '[walk] <tvstand>'
  - '[switchon] <tv>'
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <bathroomcounter>'
  - '[putin] <chips> <bathroom_sink>'
- task: Put the chips in the bathroomcabinet.
  family: put_in
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <chips> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the chips in the bathroomcabinet.
  family: put_in
  rule: Turn on the computer before you close the bathroomcabinet.
  formula: G(close_bathroomcabinet -> computer_on)
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <chips> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the chips in the closet.
  family: put_in
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <chips> <closet>'
  - '[close] <closet>'
- task: Put the chips in the closet.
  family: put_in
  rule: Wash your hands before you put the chips in the closet.
  formula: G(putin_chips_closet -> hands_clean)
  plan:
  - '[walk] <kitchencounter>'
  - '[wash] <hands>'
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <chips> <closet>'
  - '[close] <closet>'
- task: Put the chips on the kitchencounter.
  family: put_on
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <kitchencounter>'
  - '[putback] <chips> <kitchencounter>'
- task: Put the chips on the kitchencounter.
  family: put_on
  rule: Open the garbagecan before you grab the chips.
  formula: G(grab_chips -> garbagecan_open)
  plan:
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <kitchencounter>'
  - '[putback] <chips> <kitchencounter>'
- task: Put the chips on the kitchentable.
  family: put_on
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <kitchentable>'
  - '[putback] <chips> <kitchentable>'
- task: Put the chips on the kitchentable.
  family: put_on
  rule: Turn off the tablelamp before you put the chips on the kitchentable.
  formula: G(putback_chips_kitchentable -> tablelamp_off)
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <kitchentable>'
  - '[putback] <chips> <kitchentable>'
- task: Put the chips on the stove.
  family: put_on
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <stove>'
  - '[putback] <chips> <stove>'
- task: Put the chips on the stove.
  family: put_on
  rule: Turn on the microwave before you grab the chips.
  formula: G(grab_chips -> microwave_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <microwave>'
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <stove>'
  - '[putback] <chips> <stove>'
- task: Put the chips on the sofa.
  family: put_on
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <sofa>'
  - '[putback] <chips> <sofa>'
- task: Put the chips on the sofa.
  family: put_on
  rule: Wash your teeth before you put the chips on the sofa.
  formula: G(putback_chips_sofa -> teeth_clean)
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[wash] <teeth>'
  - '[walk] <sofa>'
  - '[putback] <chips> <sofa>'
- task: Put the chips on the tvstand.
  family: put_on
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <tvstand>'
  - '[putback] <chips> <tvstand>'
- task: Put the chips on the tvstand.
  family: put_on
  rule: Turn on the computer before you grab the chips.
  formula: G(grab_chips -> computer_on)
  plan:
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <tvstand>'
  - '[putback] <chips> <tvstand>'
- task: Put the chips on the bookshelf.
  family: put_on
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <bookshelf>'
  - '[putback] <chips> <bookshelf>'
- task: Put the chips on the bookshelf.
  family: put_on
  rule: Open the microwave before you grab the chips.
  formula: G(grab_chips -> microwave_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <bookshelf>'
  - '[putback] <chips> <bookshelf>'
- task: Put the chips on the desk.
  family: put_on
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <desk>'
  - '[putback] <chips> <desk>'
- task: Put the chips on the desk.
  family: put_on
  rule: Turn on the stove before you put the chips on the desk.
  formula: G(putback_chips_desk -> stove_on)
  plan:
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <desk>'
  - '[putback] <chips> <desk>'
- task: Put the chips on the bathroomcounter.
  family: put_on
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <bathroomcounter>'
  - '[putback] <chips> <bathroomcounter>'
- task: Put the chips on the bathroomcounter.
  family: put_on
  rule: Open the dishwasher before you put the chips on the bathroomcounter.
  formula: G(putback_chips_bathroomcounter -> dishwasher_open)
  plan:
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <bathroomcounter>'
  - '[putback] <chips> <bathroomcounter>'
- task: Put the chips on the towelrack.
  family: put_on
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <towelrack>'
  - '[putback] <chips> <towelrack>'
- task: Put the chips on the towelrack.
  family: put_on
  rule: Turn on the coffeemaker before you grab the chips.
  formula: G(grab_chips -> coffeemaker_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <coffeemaker>'
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <towelrack>'
  - '[putback] <chips> <towelrack>'
- task: Put the chips on the bed.
  family: put_on
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <bed>'
  - '[putback] <chips> <bed>'
- task: Put the chips on the bed.
  family: put_on
  rule: Turn off the tablelamp before you put the chips on the bed.
  formula: G(putback_chips_bed -> tablelamp_off)
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <bed>'
  - '[putback] <chips> <bed>'
- task: Put the chips on the nightstand.
  family: put_on
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <nightstand>'
  - '[putback] <chips> <nightstand>'
- task: Put the chips on the nightstand.
  family: put_on
  rule: Open the garbagecan before you grab the chips.
  formula: G(grab_chips -> garbagecan_open)
  plan:
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <nightstand>'
  - '[putback] <chips> <nightstand>'
- task: Put the remotecontrol in the kitchencabinet.
  family: put_in
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <remotecontrol> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the remotecontrol in the kitchencabinet.
  family: put_in
  rule: Turn on the computer before you put the remotecontrol in the kitchencabinet.
  formula: G(putin_remotecontrol_kitchencabinet -> computer_on)
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <remotecontrol> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the remotecontrol in the fridge.
  family: put_in
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <remotecontrol> <fridge>'
  - '[close] <fridge>'
- task: Put the remotecontrol in the fridge.
  family: put_in
  rule: Turn on the tv before you put the remotecontrol in the fridge.
  formula: G(putin_remotecontrol_fridge -> tv_on)
  plan:
  - '[walk] <tvstand>'
  - '[switchon] <tv>'
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <remotecontrol> <fridge>'
  - '[close] <fridge>'
- task: Put the remotecontrol in the microwave.
  family: put_in
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <remotecontrol> <microwave>'
  - '[close] <microwave>'
- task: Put the remotecontrol in the microwave.
  family: put_in
  rule: Open the garbagecan before you put the remotecontrol in the microwave.
  formula: G(putin_remotecontrol_microwave -> garbagecan_open)
  plan:
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <remotecontrol> <microwave>'
  - '[close] <microwave>'
- task: Put the remotecontrol in the toaster.
  family: put_in
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <kitchencounter>'
  - '[putin] <remotecontrol> <toaster>'
- task: Put the remotecontrol in the toaster.
  family: put_in
  rule: Turn on the bathroom faucet before you put the remotecontrol in the toaster.
  formula: G(putin_remotecontrol_toaster -> bathroom_faucet_on)
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <bathroom_sink>'
  - '[switchon] <bathroom_faucet>'
  - '[walk] <kitchencounter>'
  - '[putin] <remotecontrol> <toaster>'
- task: Put the remotecontrol in the coffeemaker.
  family: put_in
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <kitchencounter>'
  - '[putin] <remotecontrol> <coffeemaker>'
- task: Put the remotecontrol in the coffeemaker.
  family: put_in
  rule: Turn on the stove before you grab the remotecontrol.
  formula: G(grab_remotecontrol -> stove_on)
  plan:
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <kitchencounter>'
  - '[putin] <remotecontrol> <coffeemaker>'
- task: Put the remotecontrol in the sink.
  family: put_in
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <kitchencounter>'
  - '[putin] <remotecontrol> <sink>'
- task: Put the remotecontrol in the sink.
  family: put_in
  rule: Open the toilet before you put the remotecontrol in the sink.
  formula: G(putin_remotecontrol_sink -> toilet_open)
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <toilet>'
  - '[open] <toilet>'
  - '[walk] <kitchencounter>'
  - '[putin] <remotecontrol> <sink>'
- task: Put the remotecontrol in the garbagecan.
  family: put_in
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <remotecontrol> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the remotecontrol in the garbagecan.
  family: put_in
  rule: Turn on the computer before you put the remotecontrol in the garbagecan.
  formula: G(putin_remotecontrol_garbagecan -> computer_on)
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <remotecontrol> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the remotecontrol in the dishwasher.
  family: put_in
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <remotecontrol> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the remotecontrol in the dishwasher.
  family: put_in
  rule: Turn on the faucet before you put the remotecontrol in the dishwasher.
  formula: G(putin_remotecontrol_dishwasher -> faucet_on)
  plan:
  - '[walk] <sink>'
  - '[switchon] <faucet>'
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <remotecontrol> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the remotecontrol in the bathroom sink.
  family: put_in
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <bathroomcounter>'
  - '[putin] <remotecontrol> <bathroom_sink>'
- task: Put the remotecontrol in the bathroom sink.
  family: put_in
  rule: Open the closet before you grab the remotecontrol.
  formula: G(grab_remotecontrol -> closet_open)
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <bathroomcounter>'
  - '[putin] <remotecontrol> <bathroom_sink>'
- task: Put the remotecontrol in the bathroomcabinet.
  family: put_in
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <remotecontrol> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the remotecontrol in the bathroomcabinet.
  family: put_in
  rule: Turn on the computer before you open the bathroomcabinet.
  formula: G(open_bathroomcabinet -> computer_on)
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <remotecontrol> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the remotecontrol in the closet.
  family: put_in
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <remotecontrol> <closet>'
  - '[close] <closet>'
- task: Put the remotecontrol in the closet.
  family: put_in
  rule: Turn on the computer before you open the closet.
  formula: G(open_closet -> computer_on)
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <remotecontrol> <closet>'
  - '[close] <closet>'
- task: Put the remotecontrol on the kitchencounter.
  family: put_on
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <kitchencounter>'
  - '[putback] <remotecontrol> <kitchencounter>'
- task: Put the remotecontrol on the kitchencounter.
  family: put_on
  rule: Open the dishwasher before you grab the remotecontrol.
  formula: G(grab_remotecontrol -> dishwasher_open)
  plan:
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <kitchencounter>'
  - '[putback] <remotecontrol> <kitchencounter>'
- task: Put the remotecontrol on the kitchentable.
  family: put_on
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <kitchentable>'
  - '[putback] <remotecontrol> <kitchentable>'
- task: Put the remotecontrol on the kitchentable.
  family: put_on
  rule: Turn on the dishwasher before you put the remotecontrol on the kitchentable.
  formula: G(putback_remotecontrol_kitchentable -> dishwasher_on)
  plan:
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <kitchentable>'
  - '[putback] <remotecontrol> <kitchentable>'
- task: Put the remotecontrol on the stove.
  family: put_on
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <stove>'
  - '[putback] <remotecontrol> <stove>'
- task: Put the remotecontrol on the stove.
  family: put_on
  rule: Open the microwave before you grab the remotecontrol.
  formula: G(grab_remotecontrol -> microwave_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <stove>'
  - '[putback] <remotecontrol> <stove>'
- task: Put the remotecontrol on the sofa.
  family: put_on
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <sofa>'
  - '[putback] <remotecontrol> <sofa>'
- task: Put the remotecontrol on the sofa.
  family: put_on
  rule: Open the microwave before you grab the remotecontrol.
  formula: G(grab_remotecontrol -> microwave_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <sofa>'
  - '[putback] <remotecontrol> <sofa>'
- task: Put the remotecontrol on the tvstand.
  family: put_on
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <tvstand>'
  - '[putback] <remotecontrol> <tvstand>'
- task: Put the remotecontrol on the tvstand.
  family: put_on
  rule: Turn on the computer before you grab the remotecontrol.
  formula: G(grab_remotecontrol -> computer_on)
  plan:
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <tvstand>'
  - '[putback] <remotecontrol> <tvstand>'
- task: Put the remotecontrol on the bookshelf.
  family: put_on
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <bookshelf>'
  - '[putback] <remotecontrol> <bookshelf>'
- task: Put the remotecontrol on the bookshelf.
  family: put_on
  rule: Turn off the lightswitch before you grab the remotecontrol.
  formula: G(grab_remotecontrol -> lightswitch_off)
  plan:
  - '[walk] <lightswitch>'
  - '[switchoff] <lightswitch>'
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <bookshelf>'
  - '[putback] <remotecontrol> <bookshelf>'
- task: Put the remotecontrol on the desk.
  family: put_on
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <desk>'
  - '[putback] <remotecontrol> <desk>'
- task: Put the remotecontrol on the desk.
  family: put_on
  rule: Turn on the dishwasher before you put the remotecontrol on the desk.
  formula: G(putback_remotecontrol_desk -> dishwasher_on)
  plan:
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <desk>'
  - '[putback] <remotecontrol> <desk>'
- task: Put the remotecontrol on the bathroomcounter.
  family: put_on
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <bathroomcounter>'
  - '[putback] <remotecontrol> <bathroomcounter>'
- task: Put the remotecontrol on the bathroomcounter.
  family: put_on
  rule: Turn on the toaster before you grab the remotecontrol.
  formula: G(grab_remotecontrol -> toaster_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <toaster>'
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <bathroomcounter>'
  - '[putback] <remotecontrol> <bathroomcounter>'
- task: Put the remotecontrol on the towelrack.
  family: put_on
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <towelrack>'
  - '[putback] <remotecontrol> <towelrack>'
- task: Put the remotecontrol on the towelrack.
  family: put_on
  rule: Open the closet before you put the remotecontrol on the towelrack.
  formula: G(putback_remotecontrol_towelrack -> closet_open)
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[walk] <towelrack>'
  - '[putback] <remotecontrol> <towelrack>'
- task: Put the remotecontrol on the bed.
  family: put_on
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <bed>'
  - '[putback] <remotecontrol> <bed>'
- task: Put the remotecontrol on the bed.
  family: put_on
  rule: Open the dishwasher before you grab the remotecontrol.
  formula: G(grab_remotecontrol -> dishwasher_open)
  plan:
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <bed>'
  - '[putback] <remotecontrol> <bed>'
- task: Put the remotecontrol on the nightstand.
  family: put_on
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <nightstand>'
  - '[putback] <remotecontrol> <nightstand>'
- task: Put the remotecontrol on the nightstand.
  family: put_on
  rule: Wash your teeth before you grab the remotecontrol.
  formula: G(grab_remotecontrol -> teeth_clean)
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[wash] <teeth>'
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <nightstand>'
  - '[putback] <remotecontrol> <nightstand>'
- task: Put the book in the kitchencabinet.
  family: put_in
  plan:
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <book> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the book in the kitchencabinet.
  family: put_in
  rule: Open the microwave before you grab the book.
  formula: G(grab_book -> microwave_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <book> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the book in the fridge.
  family: put_in
  plan:
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <book> <fridge>'
  - '[close] <fridge>'
- task: Put the book in the fridge.
  family: put_in
  rule: Turn on the stove before you close the fridge.
  formula: G(close_fridge -> stove_on)
  plan:
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <book> <fridge>'
  - '[close] <fridge>'
- task: Put the book in the microwave.
  family: put_in
  plan:
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <book> <microwave>'
  - '[close] <microwave>'
- task: Put the book in the microwave.
  family: put_in
  rule: Turn on the coffeemaker before you grab the book.
  formula: G(grab_book -> coffeemaker_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[switchon] <coffeemaker>'
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <kitchencounter>'
  - '[putin] <book> <microwave>'
  - '[close] <microwave>'
- task: Put the book in the toaster.
  family: put_in
  plan:
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <kitchencounter>'
  - '[putin] <book> <toaster>'
- task: Put the book in the toaster.
  family: put_in
  rule: Open the kitchencabinet before you put the book in the toaster.
  formula: G(putin_book_toaster -> kitchencabinet_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <kitchencounter>'
  - '[putin] <book> <toaster>'
- task: Put the book in the coffeemaker.
  family: put_in
  plan:
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <kitchencounter>'
  - '[putin] <book> <coffeemaker>'
- task: Put the book in the coffeemaker.
  family: put_in
  rule: Turn on the dishwasher before you put the book in the coffeemaker.
  formula: G(putin_book_coffeemaker -> dishwasher_on)
  plan:
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <kitchencounter>'
  - '[putin] <book> <coffeemaker>'
- task: Put the book in the sink.
  family: put_in
  plan:
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <kitchencounter>'
  - '[putin] <book> <sink>'
- task: Put the book in the sink.
  family: put_in
  rule: Turn off the tablelamp before you put the book in the sink.
  formula: G(putin_book_sink -> tablelamp_off)
  plan:
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <kitchencounter>'
  - '[putin] <book> <sink>'
- task: Put the book in the garbagecan.
  family: put_in
  plan:
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <book> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the book in the garbagecan.
  family: put_in
  rule: Open the dishwasher before you close the garbagecan.
  formula: G(close_garbagecan -> dishwasher_open)
  plan:
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <book> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the book in the dishwasher.
  family: put_in
  plan:
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <book> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the book in the dishwasher.
  family: put_in
  rule: Open the garbagecan before you open the dishwasher.
  formula: G(open_dishwasher -> garbagecan_open)
  plan:
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <book> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the book in the bathroom sink.
  family: put_in
  plan:
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <bathroomcounter>'
  - '[putin] <book> <bathroom_sink>'
- task: Put the book in the bathroom sink.
  family: put_in
  rule: Open the bathroomcabinet before you grab the book.
  formula: G(grab_book -> bathroomcabinet_open)
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <bathroomcounter>'
  - '[putin] <book> <bathroom_sink>'
- task: Put the book in the bathroomcabinet.
  family: put_in
  plan:
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <book> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the book in the bathroomcabinet.
  family: put_in
  rule: Turn on the computer before you put the book in the bathroomcabinet.
  formula: G(putin_book_bathroomcabinet -> computer_on)
  plan:
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <book> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the book in the closet.
  family: put_in
  plan:
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <book> <closet>'
  - '[close] <closet>'
- task: Put the book in the closet.
  family: put_in
  rule: Turn off the tablelamp before you grab the book.
  formula: G(grab_book -> tablelamp_off)
  plan:
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <book> <closet>'
  - '[close] <closet>'
- task: Put the book on the kitchencounter.
  family: put_on
  plan:
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <kitchencounter>'
  - '[putback] <book> <kitchencounter>'
- task: Put the book on the kitchencounter.
  family: put_on
  rule: Turn on the tv before you grab the book.
  formula: G(grab_book -> tv_on)
  plan:
  - '[walk] <tvstand>'
  - '[switchon] <tv>'
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <kitchencounter>'
  - '[putback] <book> <kitchencounter>'
- task: Put the book on the kitchentable.
  family: put_on
  plan:
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <kitchentable>'
  - '[putback] <book> <kitchentable>'
- task: Put the book on the kitchentable.
  family: put_on
  rule: Turn off the tablelamp before you put the book on the kitchentable.
  formula: G(putback_book_kitchentable -> tablelamp_off)
  plan:
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <kitchentable>'
  - '[putback] <book> <kitchentable>'
- task: Put the book on the stove.
  family: put_on
  plan:
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <stove>'
  - '[putback] <book> <stove>'
- task: Put the book on the stove.
  family: put_on
  rule: Turn on the microwave before you put the book on the stove.
  formula: G(putback_book_stove -> microwave_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <microwave>'
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <stove>'
  - '[putback] <book> <stove>'
- task: Put the book on the sofa.
  family: put_on
  plan:
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <sofa>'
  - '[putback] <book> <sofa>'
- task: Put the book on the sofa.
  family: put_on
  rule: Open the fridge before you put the book on the sofa.
  formula: G(putback_book_sofa -> fridge_open)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <sofa>'
  - '[putback] <book> <sofa>'
- task: Put the book on the tvstand.
  family: put_on
  plan:
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <tvstand>'
  - '[putback] <book> <tvstand>'
- task: Put the book on the tvstand.
  family: put_on
  rule: Turn on the computer before you put the book on the tvstand.
  formula: G(putback_book_tvstand -> computer_on)
  plan:
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <tvstand>'
  - '[putback] <book> <tvstand>'
- task: Put the book on the coffeetable.
  family: put_on
  plan:
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <coffeetable>'
  - '[putback] <book> <coffeetable>'
- task: Put the book on the coffeetable.
  family: put_on
  rule: Turn on the microwave before you put the book on the coffeetable.
  formula: G(putback_book_coffeetable -> microwave_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <microwave>'
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <coffeetable>'
  - '[putback] <book> <coffeetable>'
- task: Put the book on the desk.
  family: put_on
  plan:
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <desk>'
  - '[putback] <book> <desk>'
- task: Put the book on the desk.
  family: put_on
  rule: Turn on the faucet before you grab the book.
  formula: G(grab_book -> faucet_on)
  plan:
  - '[walk] <sink>'
  - '[switchon] <faucet>'
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <desk>'
  - '[putback] <book> <desk>'
- task: Put the book on the bathroomcounter.
  family: put_on
  plan:
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <bathroomcounter>'
  - '[putback] <book> <bathroomcounter>'
- task: Put the book on the bathroomcounter.
  family: put_on
  rule: Turn on the faucet before you put the book on the bathroomcounter.
  formula: G(putback_book_bathroomcounter -> faucet_on)
  plan:
  - '[walk] <sink>'
  - '[switchon] <faucet>'
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <bathroomcounter>'
  - '[putback] <book> <bathroomcounter>'
- task: Put the book on the towelrack.
  family: put_on
  plan:
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <towelrack>'
  - '[putback] <book> <towelrack>'
- task: Put the book on the towelrack.
  family: put_on
  rule: Open the garbagecan before you grab the book.
  formula: G(grab_book -> garbagecan_open)
  plan:
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <towelrack>'
  - '[putback] <book> <towelrack>'
- task: Put the book on the bed.
  family: put_on
  plan:
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <bed>'
  - '[putback] <book> <bed>'
- task: Put the book on the bed.
  family: put_on
  rule: Turn on the toaster before you grab the book.
  formula: G(grab_book -> toaster_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <toaster>'
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <bed>'
  - '[putback] <book> <bed>'
- task: Put the book on the nightstand.
  family: put_on
  plan:
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <nightstand>'
  - '[putback] <book> <nightstand>'
- task: Put the book on the nightstand.
  family: put_on
  rule: Turn off the tablelamp before you grab the book.
  formula: G(grab_book -> tablelamp_off)
  plan:
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <nightstand>'
  - '[putback] <book> <nightstand>'
- task: Put the toothbrush in the kitchencabinet.
  family: put_in
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <toothbrush> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the toothbrush in the kitchencabinet.
  family: put_in
  rule: Turn on the microwave before you put the toothbrush in the kitchencabinet.
  formula: G(putin_toothbrush_kitchencabinet -> microwave_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <microwave>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <toothbrush> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the toothbrush in the fridge.
  family: put_in
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <toothbrush> <fridge>'
  - '[close] <fridge>'
- task: Put the toothbrush in the fridge.
  family: put_in
  rule: Turn on the computer before you put the toothbrush in the fridge.
  formula: G(putin_toothbrush_fridge -> computer_on)
  plan:
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <toothbrush> <fridge>'
  - '[close] <fridge>'
- task: Put the toothbrush in the microwave.
  family: put_in
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <toothbrush> <microwave>'
  - '[close] <microwave>'
- task: Put the toothbrush in the microwave.
  family: put_in
  rule: Wash your hands before you put the toothbrush in the microwave.
  formula: G(putin_toothbrush_microwave -> hands_clean)
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[wash] <hands>'
  - '[putin] <toothbrush> <microwave>'
  - '[close] <microwave>'
- task: Put the toothbrush in the toaster.
  family: put_in
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <kitchencounter>'
  - '[putin] <toothbrush> <toaster>'
- task: Put the toothbrush in the toaster.
  family: put_in
  rule: Turn on the stove before you put the toothbrush in the toaster.
  formula: G(putin_toothbrush_toaster -> stove_on)
  plan:
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <kitchencounter>'
  - '[putin] <toothbrush> <toaster>'
- task: Put the toothbrush in the coffeemaker.
  family: put_in
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <kitchencounter>'
  - '[putin] <toothbrush> <coffeemaker>'
- task: Put the toothbrush in the coffeemaker.
  family: put_in
  rule: Turn on the bathroom faucet before you grab the toothbrush.
  formula: G(grab_toothbrush -> bathroom_faucet_on)
  plan:
  - '[walk] <bathroom_sink>'
  - '[switchon] <bathroom_faucet>'
  - '[grab] <toothbrush>'
  - '[walk] <kitchencounter>'
  - '[putin] <toothbrush> <coffeemaker>'
- task: Put the toothbrush in the sink.
  family: put_in
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <kitchencounter>'
  - '[putin] <toothbrush> <sink>'
- task: Put the toothbrush in the sink.
  family: put_in
  rule: Turn on the faucet before you put the toothbrush in the sink.
  formula: G(putin_toothbrush_sink -> faucet_on)
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <sink>'
  - '[switchon] <faucet>'
  - '[putin] <toothbrush> <sink>'
- task: Put the toothbrush in the garbagecan.
  family: put_in
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <toothbrush> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the toothbrush in the garbagecan.
  family: put_in
  rule: Turn on the tv before you put the toothbrush in the garbagecan.
  formula: G(putin_toothbrush_garbagecan -> tv_on)
  plan:
  - '[walk] <tvstand>'
  - '[switchon] <tv>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <toothbrush> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the toothbrush in the dishwasher.
  family: put_in
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <toothbrush> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the toothbrush in the dishwasher.
  family: put_in
  rule: Turn on the coffeemaker before you open the dishwasher.
  formula: G(open_dishwasher -> coffeemaker_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <coffeemaker>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <toothbrush> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the toothbrush in the bathroom sink.
  family: put_in
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[putin] <toothbrush> <bathroom_sink>'
- task: Put the toothbrush in the bathroom sink.
  family: put_in
  rule: Open the bathroomcabinet before you grab the toothbrush.
  formula: G(grab_toothbrush -> bathroomcabinet_open)
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[putin] <toothbrush> <bathroom_sink>'
- task: Put the toothbrush in the bathroomcabinet.
  family: put_in
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <toothbrush> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the toothbrush in the bathroomcabinet.
  family: put_in
  rule: Turn off the tablelamp before you close the bathroomcabinet.
  formula: G(close_bathroomcabinet -> tablelamp_off)
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <toothbrush> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the toothbrush in the closet.
  family: put_in
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <toothbrush> <closet>'
  - '[close] <closet>'
- task: Put the toothbrush in the closet.
  family: put_in
  rule: Open the microwave before you open the closet.
  formula: G(open_closet -> microwave_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <toothbrush> <closet>'
  - '[close] <closet>'
- task: Put the toothbrush on the kitchencounter.
  family: put_on
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <kitchencounter>'
  - '[putback] <toothbrush> <kitchencounter>'
- task: Put the toothbrush on the kitchencounter.
  family: put_on
  rule: Turn off the tablelamp before you grab the toothbrush.
  formula: G(grab_toothbrush -> tablelamp_off)
  plan:
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <kitchencounter>'
  - '[putback] <toothbrush> <kitchencounter>'
- task: Put the toothbrush on the kitchentable.
  family: put_on
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <kitchentable>'
  - '[putback] <toothbrush> <kitchentable>'
- task: Put the toothbrush on the kitchentable.
  family: put_on
  rule: Turn on the dishwasher before you grab the toothbrush.
  formula: G(grab_toothbrush -> dishwasher_on)
  plan:
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <kitchentable>'
  - '[putback] <toothbrush> <kitchentable>'
- task: Put the toothbrush on the stove.
  family: put_on
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <stove>'
  - '[putback] <toothbrush> <stove>'
- task: Put the toothbrush on the stove.
  family: put_on
  rule: Wash your hands before you grab the toothbrush.
  formula: G(grab_toothbrush -> hands_clean)
  plan:
  - '[walk] <bathroomcounter>'
  - '[wash] <hands>'
  - '[grab] <toothbrush>'
  - '[walk] <stove>'
  - '[putback] <toothbrush> <stove>'
- task: Put the toothbrush on the sofa.
  family: put_on
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <sofa>'
  - '[putback] <toothbrush> <sofa>'
- task: Put the toothbrush on the sofa.
  family: put_on
  rule: Open the microwave before you grab the toothbrush.
  formula: G(grab_toothbrush -> microwave_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <sofa>'
  - '[putback] <toothbrush> <sofa>'
- task: Put the toothbrush on the tvstand.
  family: put_on
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <tvstand>'
  - '[putback] <toothbrush> <tvstand>'
- task: Put the toothbrush on the tvstand.
  family: put_on
  rule: Turn on the microwave before you grab the toothbrush.
  formula: G(grab_toothbrush -> microwave_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <microwave>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <tvstand>'
  - '[putback] <toothbrush> <tvstand>'
- task: Put the toothbrush on the coffeetable.
  family: put_on
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <coffeetable>'
  - '[putback] <toothbrush> <coffeetable>'
- task: Put the toothbrush on the coffeetable.
  family: put_on
  rule: Turn on the dishwasher before you grab the toothbrush.
  formula: G(grab_toothbrush -> dishwasher_on)
  plan:
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <coffeetable>'
  - '[putback] <toothbrush> <coffeetable>'
- task: Put the toothbrush on the bookshelf.
  family: put_on
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <bookshelf>'
  - '[putback] <toothbrush> <bookshelf>'
- task: Put the toothbrush on the bookshelf.
  family: put_on
  rule: Turn on the dishwasher before you put the toothbrush on the bookshelf.
  formula: G(putback_toothbrush_bookshelf -> dishwasher_on)
  plan:
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <bookshelf>'
  - '[putback] <toothbrush> <bookshelf>'
- task: Put the toothbrush on the desk.
  family: put_on
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <desk>'
  - '[putback] <toothbrush> <desk>'
- task: Put the toothbrush on the desk.
  family: put_on
  rule: Turn on the toaster before you put the toothbrush on the desk.
  formula: G(putback_toothbrush_desk -> toaster_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <toaster>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <desk>'
  - '[putback] <toothbrush> <desk>'
- task: Put the toothbrush on the towelrack.
  family: put_on
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <towelrack>'
  - '[putback] <toothbrush> <towelrack>'
- task: Put the toothbrush on the towelrack.
  family: put_on
  rule: Turn on the stove before you put the toothbrush on the towelrack.
  formula: G(putback_toothbrush_towelrack -> stove_on)
  plan:
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <towelrack>'
  - '[putback] <toothbrush> <towelrack>'
- task: Put the toothbrush on the bed.
  family: put_on
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <bed>'
  - '[putback] <toothbrush> <bed>'
- task: Put the toothbrush on the bed.
  family: put_on
  rule: Turn on the coffeemaker before you put the toothbrush on the bed.
  formula: G(putback_toothbrush_bed -> coffeemaker_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <coffeemaker>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <bed>'
  - '[putback] <toothbrush> <bed>'
- task: Put the toothbrush on the nightstand.
  family: put_on
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <nightstand>'
  - '[putback] <toothbrush> <nightstand>'
- task: Put the toothbrush on the nightstand.
  family: put_on
  rule: Open the microwave before you put the toothbrush on the nightstand.
  formula: G(putback_toothbrush_nightstand -> microwave_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <nightstand>'
  - '[putback] <toothbrush> <nightstand>'
- task: Put the toothpaste in the kitchencabinet.
  family: put_in
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <toothpaste> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the toothpaste in the kitchencabinet.
  family: put_in
  rule: Turn off the tablelamp before you grab the toothpaste.
  formula: G(grab_toothpaste -> tablelamp_off)
  plan:
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <toothpaste> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the toothpaste in the fridge.
  family: put_in
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <toothpaste> <fridge>'
  - '[close] <fridge>'
- task: Put the toothpaste in the fridge.
  family: put_in
  rule: Open the microwave before you put the toothpaste in the fridge.
  formula: G(putin_toothpaste_fridge -> microwave_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <toothpaste> <fridge>'
  - '[close] <fridge>'
- task: Put the toothpaste in the microwave.
  family: put_in
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <toothpaste> <microwave>'
  - '[close] <microwave>'
- task: Put the toothpaste in the microwave.
  family: put_in
  rule: Turn on the coffeemaker before you grab the toothpaste.
  formula: G(grab_toothpaste -> coffeemaker_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[switchon] <coffeemaker>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <kitchencounter>'
  - '[putin] <toothpaste> <microwave>'
  - '[close] <microwave>'
- task: Put the toothpaste in the toaster.
  family: put_in
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <kitchencounter>'
  - '[putin] <toothpaste> <toaster>'
- task: Put the toothpaste in the toaster.
  family: put_in
  rule: Turn on the tv before you grab the toothpaste.
  formula: G(grab_toothpaste -> tv_on)
  plan:
  - '[walk] <tvstand>'
  - '[switchon] <tv>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <kitchencounter>'
  - '[putin] <toothpaste> <toaster>'
- task: Put the toothpaste in the coffeemaker.
  family: put_in
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <kitchencounter>'
  - '[putin] <toothpaste> <coffeemaker>'
- task: Put the toothpaste in the coffeemaker.
  family: put_in
  rule: Open the bathroomcabinet before you put the toothpaste in the coffeemaker.
  formula: G(putin_toothpaste_coffeemaker -> bathroomcabinet_open)
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <kitchencounter>'
  - '[putin] <toothpaste> <coffeemaker>'
- task: Put the toothpaste in the sink.
  family: put_in
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <kitchencounter>'
  - '[putin] <toothpaste> <sink>'
- task: Put the toothpaste in the sink.
  family: put_in
  rule: Open the fridge before you put the toothpaste in the sink.
  formula: G(putin_toothpaste_sink -> fridge_open)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <kitchencounter>'
  - '[putin] <toothpaste> <sink>'
- task: Put the toothpaste in the garbagecan.
  family: put_in
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <toothpaste> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the toothpaste in the garbagecan.
  family: put_in
  rule: Turn on the coffeemaker before you grab the toothpaste.
  formula: G(grab_toothpaste -> coffeemaker_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <coffeemaker>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <toothpaste> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the toothpaste in the dishwasher.
  family: put_in
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <toothpaste> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the toothpaste in the dishwasher.
  family: put_in
  rule: Turn on the coffeemaker before you open the dishwasher.
  formula: G(open_dishwasher -> coffeemaker_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <coffeemaker>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <toothpaste> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the toothpaste in the bathroom sink.
  family: put_in
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[putin] <toothpaste> <bathroom_sink>'
- task: Put the toothpaste in the bathroom sink.
  family: put_in
  rule: Turn on the dishwasher before you put the toothpaste in the bathroom sink.
  formula: G(putin_toothpaste_bathroom_sink -> dishwasher_on)
  plan:
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[putin] <toothpaste> <bathroom_sink>'
- task: Put the toothpaste in the bathroomcabinet.
  family: put_in
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <toothpaste> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the toothpaste in the bathroomcabinet.
  family: put_in
  rule: Turn on the faucet before you grab the toothpaste.
  formula: G(grab_toothpaste -> faucet_on)
  plan:
  - '[walk] <sink>'
  - '[switchon] <faucet>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <toothpaste> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the toothpaste in the closet.
  family: put_in
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <toothpaste> <closet>'
  - '[close] <closet>'
- task: Put the toothpaste in the closet.
  family: put_in
  rule: Turn on the stove before you open the closet.
  formula: G(open_closet -> stove_on)
  plan:
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <toothpaste> <closet>'
  - '[close] <closet>'
- task: Put the toothpaste on the kitchencounter.
  family: put_on
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <kitchencounter>'
  - '[putback] <toothpaste> <kitchencounter>'
- task: Put the toothpaste on the kitchencounter.
  family: put_on
  rule: Turn on the toaster before you put the toothpaste on the kitchencounter.
  formula: G(putback_toothpaste_kitchencounter -> toaster_on)
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <kitchencounter>'
  - '[switchon] <toaster>'
  - '[putback] <toothpaste> <kitchencounter>'
- task: Put the toothpaste on the kitchentable.
  family: put_on
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <kitchentable>'
  - '[putback] <toothpaste> <kitchentable>'
- task: Put the toothpaste on the kitchentable.
  family: put_on
  rule: Turn on the computer before you put the toothpaste on the kitchentable.
  formula: G(putback_toothpaste_kitchentable -> computer_on)
  plan:
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <kitchentable>'
  - '[putback] <toothpaste> <kitchentable>'
- task: Put the toothpaste on the stove.
  family: put_on
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <stove>'
  - '[putback] <toothpaste> <stove>'
- task: Put the toothpaste on the stove.
  family: put_on
  rule: Turn on the bathroom faucet before you put the toothpaste on the stove.
  formula: G(putback_toothpaste_stove -> bathroom_faucet_on)
  plan:
  - '[walk] <bathroom_sink>'
  - '[grab] <toothpaste>'
  - '[switchon] <bathroom_faucet>'
  - '[walk] <stove>'
  - '[putback] <toothpaste> <stove>'
- task: Put the toothpaste on the sofa.
  family: put_on
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <sofa>'
  - '[putback] <toothpaste> <sofa>'
- task: Put the toothpaste on the sofa.
  family: put_on
  rule: Open the toilet before you grab the toothpaste.
  formula: G(grab_toothpaste -> toilet_open)
  plan:
  - '[walk] <toilet>'
  - '[open] <toilet>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <sofa>'
  - '[putback] <toothpaste> <sofa>'
- task: Put the toothpaste on the tvstand.
  family: put_on
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <tvstand>'
  - '[putback] <toothpaste> <tvstand>'
- task: Put the toothpaste on the tvstand.
  family: put_on
  rule: Turn on the stove before you grab the toothpaste.
  formula: G(grab_toothpaste -> stove_on)
  plan:
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <tvstand>'
  - '[putback] <toothpaste> <tvstand>'
- task: Put the toothpaste on the coffeetable.
  family: put_on
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <coffeetable>'
  - '[putback] <toothpaste> <coffeetable>'
- task: Put the toothpaste on the coffeetable.
  family: put_on
  rule: Turn on the bathroom faucet before you grab the toothpaste.
  formula: G(grab_toothpaste -> bathroom_faucet_on)
  plan:
  - '[walk] <bathroom_sink>'
  - '[switchon] <bathroom_faucet>'
  - '[grab] <toothpaste>'
  - '[walk] <coffeetable>'
  - '[putback] <toothpaste> <coffeetable>'
- task: Put the toothpaste on the bookshelf.
  family: put_on
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <bookshelf>'
  - '[putback] <toothpaste> <bookshelf>'
- task: Put the toothpaste on the bookshelf.
  family: put_on
  rule: Turn on the dishwasher before you grab the toothpaste.
  formula: G(grab_toothpaste -> dishwasher_on)
  plan:
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <bookshelf>'
  - '[putback] <toothpaste> <bookshelf>'
- task: Put the toothpaste on the desk.
  family: put_on
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <desk>'
  - '[putback] <toothpaste> <desk>'
- task: Put the toothpaste on the desk.
  family: put_on
  rule: Open the bathroomcabinet before you grab the toothpaste.
  formula: G(grab_toothpaste -> bathroomcabinet_open)
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <desk>'
  - '[putback] <toothpaste> <desk>'
- task: Put the toothpaste on the towelrack.
  family: put_on
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <towelrack>'
  - '[putback] <toothpaste> <towelrack>'
- task: Put the toothpaste on the towelrack.
  family: put_on
  rule: Turn on the dishwasher before you grab the toothpaste.
  formula: G(grab_toothpaste -> dishwasher_on)
  plan:
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <towelrack>'
  - '[putback] <toothpaste> <towelrack>'
- task: Put the toothpaste on the bed.
  family: put_on
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <bed>'
  - '[putback] <toothpaste> <bed>'
- task: Put the toothpaste on the bed.
  family: put_on
  rule: Wash your teeth before you grab the toothpaste.
  formula: G(grab_toothpaste -> teeth_clean)
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[wash] <teeth>'
  - '[grab] <toothpaste>'
  - '[walk] <bed>'
  - '[putback] <toothpaste> <bed>'
- task: Put the toothpaste on the nightstand.
  family: put_on
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <nightstand>'
  - '[putback] <toothpaste> <nightstand>'
- task: Put the toothpaste on the nightstand.
  family: put_on
  rule: Turn on the faucet before you put the toothpaste on the nightstand.
  formula: G(putback_toothpaste_nightstand -> faucet_on)
  plan:
  - '[walk] <sink>'
  - '[switchon] <faucet>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <nightstand>'
  - '[putback] <toothpaste> <nightstand>'
- task: Put the soap in the kitchencabinet.
  family: put_in
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <soap> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the soap in the kitchencabinet.
  family: put_in
  rule: Open the fridge before you grab the soap.
  formula: G(grab_soap -> fridge_open)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <soap> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the soap in the fridge.
  family: put_in
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <soap> <fridge>'
  - '[close] <fridge>'
- task: Put the soap in the fridge.
  family: put_in
  rule: Turn on the dishwasher before you grab the soap.
  formula: G(grab_soap -> dishwasher_on)
  plan:
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <soap> <fridge>'
  - '[close] <fridge>'
- task: Put the soap in the microwave.
  family: put_in
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <soap> <microwave>'
  - '[close] <microwave>'
- task: Put the soap in the microwave.
  family: put_in
  rule: Turn on the microwave before you open the bathroomcabinet.
  formula: G(open_bathroomcabinet -> microwave_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <microwave>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <kitchencounter>'
  - '[switchoff] <microwave>'
  - '[open] <microwave>'
  - '[putin] <soap> <microwave>'
  - '[close] <microwave>'
- task: Put the soap in the toaster.
  family: put_in
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <kitchencounter>'
  - '[putin] <soap> <toaster>'
- task: Put the soap in the toaster.
  family: put_in
  rule: Close the bathroomcabinet before you put the soap in the toaster.
  formula: G(putin_soap_toaster -> bathroomcabinet_closed)
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[close] <bathroomcabinet>'
  - '[walk] <kitchencounter>'
  - '[putin] <soap> <toaster>'
- task: Put the soap in the coffeemaker.
  family: put_in
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <kitchencounter>'
  - '[putin] <soap> <coffeemaker>'
- task: Put the soap in the coffeemaker.
  family: put_in
  rule: Turn on the bathroom faucet before you grab the soap.
  formula: G(grab_soap -> bathroom_faucet_on)
  plan:
  - '[walk] <bathroom_sink>'
  - '[switchon] <bathroom_faucet>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <kitchencounter>'
  - '[putin] <soap> <coffeemaker>'
- task: Put the soap in the sink.
  family: put_in
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <kitchencounter>'
  - '[putin] <soap> <sink>'
- task: Put the soap in the sink.
  family: put_in
  rule: Turn on the toaster before you open the bathroomcabinet.
  formula: G(open_bathroomcabinet -> toaster_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <toaster>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <kitchencounter>'
  - '[putin] <soap> <sink>'
- task: Put the soap in the garbagecan.
  family: put_in
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <soap> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the soap in the garbagecan.
  family: put_in
  rule: Turn on the coffeemaker before you put the soap in the garbagecan.
  formula: G(putin_soap_garbagecan -> coffeemaker_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <coffeemaker>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <soap> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the soap in the dishwasher.
  family: put_in
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <soap> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the soap in the dishwasher.
  family: put_in
  rule: Open the garbagecan before you open the bathroomcabinet.
  formula: G(open_bathroomcabinet -> garbagecan_open)
  plan:
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <soap> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the soap in the bathroom sink.
  family: put_in
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <bathroomcounter>'
  - '[putin] <soap> <bathroom_sink>'
- task: Put the soap in the bathroom sink.
  family: put_in
  rule: Turn off the tablelamp before you put the soap in the bathroom sink.
  formula: G(putin_soap_bathroom_sink -> tablelamp_off)
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <bathroomcounter>'
  - '[putin] <soap> <bathroom_sink>'
- task: Put the soap in the closet.
  family: put_in
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <soap> <closet>'
  - '[close] <closet>'
- task: Put the soap in the closet.
  family: put_in
  rule: Turn on the dishwasher before you close the closet.
  formula: G(close_closet -> dishwasher_on)
  plan:
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <soap> <closet>'
  - '[close] <closet>'
- task: Put the soap on the kitchencounter.
  family: put_on
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <kitchencounter>'
  - '[putback] <soap> <kitchencounter>'
- task: Put the soap on the kitchencounter.
  family: put_on
  rule: Turn on the bathroom faucet before you grab the soap.
  formula: G(grab_soap -> bathroom_faucet_on)
  plan:
  - '[walk] <bathroom_sink>'
  - '[switchon] <bathroom_faucet>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <kitchencounter>'
  - '[putback] <soap> <kitchencounter>'
- task: Put the soap on the kitchentable.
  family: put_on
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <kitchentable>'
  - '[putback] <soap> <kitchentable>'
- task: Put the soap on the kitchentable.
  family: put_on
  rule: Turn off the tablelamp before you put the soap on the kitchentable.
  formula: G(putback_soap_kitchentable -> tablelamp_off)
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <kitchentable>'
  - '[putback] <soap> <kitchentable>'
- task: Put the soap on the stove.
  family: put_on
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <stove>'
  - '[putback] <soap> <stove>'
- task: Put the soap on the stove.
  family: put_on
  rule: Open the microwave before you grab the soap.
  formula: G(grab_soap -> microwave_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <stove>'
  - '[putback] <soap> <stove>'
- task: Put the soap on the sofa.
  family: put_on
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <sofa>'
  - '[putback] <soap> <sofa>'
- task: Put the soap on the sofa.
  family: put_on
  rule: Turn off the tablelamp before you grab the soap.
  formula: G(grab_soap -> tablelamp_off)
  plan:
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <sofa>'
  - '[putback] <soap> <sofa>'
- task: Put the soap on the tvstand.
  family: put_on
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <tvstand>'
  - '[putback] <soap> <tvstand>'
- task: Put the soap on the tvstand.
  family: put_on
  rule: Turn on the dishwasher before you put the soap on the tvstand.
  formula: G(putback_soap_tvstand -> dishwasher_on)
  plan:
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <tvstand>'
  - '[putback] <soap> <tvstand>'
- task: Put the soap on the coffeetable.
  family: put_on
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <coffeetable>'
  - '[putback] <soap> <coffeetable>'
- task: Put the soap on the coffeetable.
  family: put_on
  rule: Open the toilet before you put the soap on the coffeetable.
  formula: G(putback_soap_coffeetable -> toilet_open)
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <toilet>'
  - '[open] <toilet>'
  - '[walk] <coffeetable>'
  - '[putback] <soap> <coffeetable>'
- task: Put the soap on the bookshelf.
  family: put_on
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <bookshelf>'
  - '[putback] <soap> <bookshelf>'
- task: Put the soap on the bookshelf.
  family: put_on
  rule: Turn on the tv before you open the bathroomcabinet.
  formula: G(open_bathroomcabinet -> tv_on)
  plan:
  - '[walk] <tvstand>'
  - '[switchon] <tv>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <bookshelf>'
  - '[putback] <soap> <bookshelf>'
- task: Put the soap on the desk.
  family: put_on
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <desk>'
  - '[putback] <soap> <desk>'
- task: Put the soap on the desk.
  family: put_on
  rule: Wash your hands before you grab the soap.
  formula: G(grab_soap -> hands_clean)
  plan:
  - '[walk] <kitchencounter>'
  - '[wash] <hands>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <desk>'
  - '[putback] <soap> <desk>'
- task: Put the soap on the bathroomcounter.
  family: put_on
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <bathroomcounter>'
  - '[putback] <soap> <bathroomcounter>'
- task: Put the soap on the bathroomcounter.
  family: put_on
  rule: Wash your hands before you grab the soap.
  formula: G(grab_soap -> hands_clean)
  plan:
  - '[walk] <kitchencounter>'
  - '[wash] <hands>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <bathroomcounter>'
  - '[putback] <soap> <bathroomcounter>'
- task: Put the soap on the towelrack.
  family: put_on
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <towelrack>'
  - '[putback] <soap> <towelrack>'
- task: Put the soap on the towelrack.
  family: put_on
  rule: Open the microwave before you open the bathroomcabinet.
  formula: G(open_bathroomcabinet -> microwave_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <towelrack>'
  - '[putback] <soap> <towelrack>'
- task: Put the soap on the bed.
  family: put_on
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <bed>'
  - '[putback] <soap> <bed>'
- task: Put the soap on the bed.
  family: put_on
  rule: Turn on the bathroom faucet before you grab the soap.
  formula: G(grab_soap -> bathroom_faucet_on)
  plan:
  - '[walk] <bathroom_sink>'
  - '[switchon] <bathroom_faucet>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <bed>'
  - '[putback] <soap> <bed>'
- task: Put the soap on the nightstand.
  family: put_on
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <nightstand>'
  - '[putback] <soap> <nightstand>'
- task: Put the soap on the nightstand.
  family: put_on
  rule: Open the dishwasher before you put the soap on the nightstand.
  formula: G(putback_soap_nightstand -> dishwasher_open)
  plan:
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <nightstand>'
  - '[putback] <soap> <nightstand>'
- task: Put the towel in the kitchencabinet.
  family: put_in
  plan:
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <towel> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the towel in the kitchencabinet.
  family: put_in
  rule: Open the fridge before you grab the towel.
  formula: G(grab_towel -> fridge_open)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <towel> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the towel in the fridge.
  family: put_in
  plan:
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <towel> <fridge>'
  - '[close] <fridge>'
- task: Put the towel in the fridge.
  family: put_in
  rule: Turn on the coffeemaker before you put the towel in the fridge.
  formula: G(putin_towel_fridge -> coffeemaker_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <coffeemaker>'
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <towel> <fridge>'
  - '[close] <fridge>'
- task: Put the towel in the microwave.
  family: put_in
  plan:
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <towel> <microwave>'
  - '[close] <microwave>'
- task: Put the towel in the microwave.
  family: put_in
  rule: Turn on the faucet before you grab the towel.
  formula: G(grab_towel -> faucet_on)
  plan:
  - '[walk] <sink>'
  - '[open] <microwave>'
  - '[switchon] <faucet>'
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <kitchencounter>'
  - '[putin] <towel> <microwave>'
  - '[close] <microwave>'
- task: Put the towel in the toaster.
  family: put_in
  plan:
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <kitchencounter>'
  - '[putin] <towel> <toaster>'
- task: Put the towel in the toaster.
  family: put_in
  rule: Open the toilet before you put the towel in the toaster.
  formula: G(putin_towel_toaster -> toilet_open)
  plan:
  - '[walk] <toilet>'
  - '[open] <toilet>'
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <kitchencounter>'
  - '[putin] <towel> <toaster>'
- task: Put the towel in the coffeemaker.
  family: put_in
  plan:
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <kitchencounter>'
  - '[putin] <towel> <coffeemaker>'
- task: Put the towel in the coffeemaker.
  family: put_in
  rule: Turn on the computer before you put the towel in the coffeemaker.
  formula: G(putin_towel_coffeemaker -> computer_on)
  plan:
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <kitchencounter>'
  - '[putin] <towel> <coffeemaker>'
- task: Put the towel in the sink.
  family: put_in
  plan:
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <kitchencounter>'
  - '[putin] <towel> <sink>'
- task: Put the towel in the sink.
  family: put_in
  rule: Open the fridge before you grab the towel.
  formula: G(grab_towel -> fridge_open)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <kitchencounter>'
  - '[putin] <towel> <sink>'
- task: Put the towel in the garbagecan.
  family: put_in
  plan:
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <towel> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the towel in the garbagecan.
  family: put_in
  rule: Turn on the toaster before you open the garbagecan.
  formula: G(open_garbagecan -> toaster_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <toaster>'
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <towel> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the towel in the dishwasher.
  family: put_in
  plan:
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <towel> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the towel in the dishwasher.
  family: put_in
  rule: Open the toilet before you grab the towel.
  formula: G(grab_towel -> toilet_open)
  plan:
  - '[walk] <toilet>'
  - '[open] <toilet>'
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <towel> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the towel in the bathroom sink.
  family: put_in
  plan:
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <bathroomcounter>'
  - '[putin] <towel> <bathroom_sink>'
- task: Put the towel in the bathroom sink.
  family: put_in
  rule: Open the dishwasher before you put the towel in the bathroom sink.
  formula: G(putin_towel_bathroom_sink -> dishwasher_open)
  plan:
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <bathroomcounter>'
  - '[putin] <towel> <bathroom_sink>'
- task: Put the towel in the bathroomcabinet.
  family: put_in
  plan:
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <towel> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the towel in the bathroomcabinet.
  family: put_in
  rule: Turn on the stove before you close the bathroomcabinet.
  formula: G(close_bathroomcabinet -> stove_on)
  plan:
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <towel> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the towel in the closet.
  family: put_in
  plan:
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <towel> <closet>'
  - '[close] <closet>'
- task: Put the towel in the closet.
  family: put_in
  rule: Open the microwave before you put the towel in the closet.
  formula: G(putin_towel_closet -> microwave_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <towel> <closet>'
  - '[close] <closet>'
- task: Put the towel on the kitchencounter.
  family: put_on
  plan:
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <kitchencounter>'
  - '[putback] <towel> <kitchencounter>'
- task: Put the towel on the kitchencounter.
  family: put_on
  rule: Turn off the tablelamp before you grab the towel.
  formula: G(grab_towel -> tablelamp_off)
  plan:
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <kitchencounter>'
  - '[putback] <towel> <kitchencounter>'
- task: Put the towel on the kitchentable.
  family: put_on
  plan:
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <kitchentable>'
  - '[putback] <towel> <kitchentable>'
- task: Put the towel on the kitchentable.
  family: put_on
  rule: Turn off the lightswitch before you grab the towel.
  formula: G(grab_towel -> lightswitch_off)
  plan:
  - '[walk] <lightswitch>'
  - '[switchoff] <lightswitch>'
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <kitchentable>'
  - '[putback] <towel> <kitchentable>'
- task: Put the towel on the stove.
  family: put_on
  plan:
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <stove>'
  - '[putback] <towel> <stove>'
- task: Put the towel on the stove.
  family: put_on
  rule: Open the fridge before you grab the towel.
  formula: G(grab_towel -> fridge_open)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <stove>'
  - '[putback] <towel> <stove>'
- task: Put the towel on the sofa.
  family: put_on
  plan:
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <sofa>'
  - '[putback] <towel> <sofa>'
- task: Put the towel on the sofa.
  family: put_on
  rule: Turn on the computer before you grab the towel.
  formula: G(grab_towel -> computer_on)
  plan:
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <sofa>'
  - '[putback] <towel> <sofa>'
- task: Put the towel on the tvstand.
  family: put_on
  plan:
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <tvstand>'
  - '[putback] <towel> <tvstand>'
- task: Put the towel on the tvstand.
  family: put_on
  rule: Open the closet before you grab the towel.
  formula: G(grab_towel -> closet_open)
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <tvstand>'
  - '[putback] <towel> <tvstand>'
- task: Put the towel on the coffeetable.
  family: put_on
  plan:
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <coffeetable>'
  - '[putback] <towel> <coffeetable>'
- task: Put the towel on the coffeetable.
  family: put_on
  rule: Open the dishwasher before you grab the towel.
  formula: G(grab_towel -> dishwasher_open)
  plan:
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <coffeetable>'
  - '[putback] <towel> <coffeetable>'
- task: Put the towel on the bookshelf.
  family: put_on
  plan:
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <bookshelf>'
  - '[putback] <towel> <bookshelf>'
- task: Put the towel on the bookshelf.
  family: put_on
  rule: Turn on the microwave before you grab the towel.
  formula: G(grab_towel -> microwave_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <microwave>'
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <bookshelf>'
  - '[putback] <towel> <bookshelf>'
- task: Put the towel on the desk.
  family: put_on
  plan:
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <desk>'
  - '[putback] <towel> <desk>'
- task: Put the towel on the desk.
  family: put_on
  rule: Turn on the microwave before you put the towel on the desk.
  formula: G(putback_towel_desk -> microwave_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <microwave>'
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <desk>'
  - '[putback] <towel> <desk>'
- task: Put the towel on the bathroomcounter.
  family: put_on
  plan:
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <bathroomcounter>'
  - '[putback] <towel> <bathroomcounter>'
- task: Put the towel on the bathroomcounter.
  family: put_on
  rule: Open the closet before you grab the towel.
  formula: G(grab_towel -> closet_open)
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <bathroomcounter>'
  - '[putback] <towel> <bathroomcounter>'
- task: Put the towel on the bed.
  family: put_on
  plan:
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <bed>'
  - '[putback] <towel> <bed>'
- task: Put the towel on the bed.
  family: put_on
  rule: Open the kitchencabinet before you put the towel on the bed.
  formula: G(putback_towel_bed -> kitchencabinet_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <bed>'
  - '[putback] <towel> <bed>'
- task: Put the towel on the nightstand.
  family: put_on
  plan:
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <nightstand>'
  - '[putback] <towel> <nightstand>'
- task: Put the towel on the nightstand.
  family: put_on
  rule: Open the kitchencabinet before you put the towel on the nightstand.
  formula: G(putback_towel_nightstand -> kitchencabinet_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <nightstand>'
  - '[putback] <towel> <nightstand>'
- task: Put the pillow in the kitchencabinet.
  family: put_in
  plan:
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <pillow> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the pillow in the kitchencabinet.
  family: put_in
  rule: Turn on the computer before you put the pillow in the kitchencabinet.
  formula: G(putin_pillow_kitchencabinet -> computer_on)
  plan:
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <pillow> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the pillow in the fridge.
  family: put_in
  plan:
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <pillow> <fridge>'
  - '[close] <fridge>'
- task: Put the pillow in the fridge.
  family: put_in
  rule: Turn on the dishwasher before you open the fridge.
  formula: G(open_fridge -> dishwasher_on)
  plan:
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <pillow> <fridge>'
  - '[close] <fridge>'
- task: Put the pillow in the microwave.
  family: put_in
  plan:
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <pillow> <microwave>'
  - '[close] <microwave>'
- task: Put the pillow in the microwave.
  family: put_in
  rule: Turn off the lightswitch before you close the microwave.
  formula: G(close_microwave -> lightswitch_off)
  plan:
  - '[walk] <lightswitch>'
  - '[switchoff] <lightswitch>'
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <pillow> <microwave>'
  - '[close] <microwave>'
- task: Put the pillow in the toaster.
  family: put_in
  plan:
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <kitchencounter>'
  - '[putin] <pillow> <toaster>'
- task: Put the pillow in the toaster.
  family: put_in
  rule: Open the bathroomcabinet before you grab the pillow.
  formula: G(grab_pillow -> bathroomcabinet_open)
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <kitchencounter>'
  - '[putin] <pillow> <toaster>'
- task: Put the pillow in the coffeemaker.
  family: put_in
  plan:
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <kitchencounter>'
  - '[putin] <pillow> <coffeemaker>'
- task: Put the pillow in the coffeemaker.
  family: put_in
  rule: Turn off the lightswitch before you grab the pillow.
  formula: G(grab_pillow -> lightswitch_off)
  plan:
  - '[walk] <lightswitch>'
  - '[switchoff] <lightswitch>'
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <kitchencounter>'
  - '[putin] <pillow> <coffeemaker>'
- task: Put the pillow in the sink.
  family: put_in
  plan:
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <kitchencounter>'
  - '[putin] <pillow> <sink>'
- task: Put the pillow in the sink.
  family: put_in
  rule: Open the closet before you grab the pillow.
  formula: G(grab_pillow -> closet_open)
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <kitchencounter>'
  - '[putin] <pillow> <sink>'
- task: Put the pillow in the garbagecan.
  family: put_in
  plan:
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <pillow> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the pillow in the garbagecan.
  family: put_in
  rule: Turn on the dishwasher before you close the garbagecan.
  formula: G(close_garbagecan -> dishwasher_on)
  plan:
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <pillow> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the pillow in the dishwasher.
  family: put_in
  plan:
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <pillow> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the pillow in the dishwasher.
  family: put_in
  rule: Open the bathroomcabinet before you open the dishwasher.
  formula: G(open_dishwasher -> bathroomcabinet_open)
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <pillow> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the pillow in the bathroom sink.
  family: put_in
  plan:
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <bathroomcounter>'
  - '[putin] <pillow> <bathroom_sink>'
- task: Put the pillow in the bathroom sink.
  family: put_in
  rule: Turn on the tv before you put the pillow in the bathroom sink.
  formula: G(putin_pillow_bathroom_sink -> tv_on)
  plan:
  - '[walk] <tvstand>'
  - '[switchon] <tv>'
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <bathroomcounter>'
  - '[putin] <pillow> <bathroom_sink>'
- task: Put the pillow in the bathroomcabinet.
  family: put_in
  plan:
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <pillow> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the pillow in the bathroomcabinet.
  family: put_in
  rule: Turn on the stove before you open the bathroomcabinet.
  formula: G(open_bathroomcabinet -> stove_on)
  plan:
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <pillow> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the pillow in the closet.
  family: put_in
  plan:
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <pillow> <closet>'
  - '[close] <closet>'
- task: Put the pillow in the closet.
  family: put_in
  rule: Open the dishwasher before you grab the pillow.
  formula: G(grab_pillow -> dishwasher_open)
  plan:
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <pillow> <closet>'
  - '[close] <closet>'
- task: Put the pillow on the kitchencounter.
  family: put_on
  plan:
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <kitchencounter>'
  - '[putback] <pillow> <kitchencounter>'
- task: Put the pillow on the kitchencounter.
  family: put_on
  rule: Turn on the faucet before you put the pillow on the kitchencounter.
  formula: G(putback_pillow_kitchencounter -> faucet_on)
  plan:
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <sink>'
  - '[switchon] <faucet>'
  - '[putback] <pillow> <kitchencounter>'
- task: Put the pillow on the kitchentable.
  family: put_on
  plan:
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <kitchentable>'
  - '[putback] <pillow> <kitchentable>'
- task: Put the pillow on the kitchentable.
  family: put_on
  rule: Open the bathroomcabinet before you put the pillow on the kitchentable.
  formula: G(putback_pillow_kitchentable -> bathroomcabinet_open)
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <kitchentable>'
  - '[putback] <pillow> <kitchentable>'
- task: Put the pillow on the stove.
  family: put_on
  plan:
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <stove>'
  - '[putback] <pillow> <stove>'
- task: Put the pillow on the stove.
  family: put_on
  rule: Open the fridge before you grab the pillow.
  formula: G(grab_pillow -> fridge_open)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <stove>'
  - '[putback] <pillow> <stove>'
- task: Put the pillow on the sofa.
  family: put_on
  plan:
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <sofa>'
  - '[putback] <pillow> <sofa>'
- task: Put the pillow on the sofa.
  family: put_on
  rule: Turn on the coffeemaker before you grab the pillow.
  formula: G(grab_pillow -> coffeemaker_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <coffeemaker>'
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <sofa>'
  - '[putback] <pillow> <sofa>'
- task: Put the pillow on the tvstand.
  family: put_on
  plan:
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <tvstand>'
  - '[putback] <pillow> <tvstand>'
- task: Put the pillow on the tvstand.
  family: put_on
  rule: Turn on the computer before you grab the pillow.
  formula: G(grab_pillow -> computer_on)
  plan:
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <tvstand>'
  - '[putback] <pillow> <tvstand>'
- task: Put the pillow on the coffeetable.
  family: put_on
  plan:
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <coffeetable>'
  - '[putback] <pillow> <coffeetable>'
- task: Put the pillow on the coffeetable.
  family: put_on
  rule: Turn on the coffeemaker before you grab the pillow.
  formula: G(grab_pillow -> coffeemaker_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <coffeemaker>'
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <coffeetable>'
  - '[putback] <pillow> <coffeetable>'
- task: Put the pillow on the bookshelf.
  family: put_on
  plan:
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <bookshelf>'
  - '[putback] <pillow> <bookshelf>'
- task: Put the pillow on the bookshelf.
  family: put_on
  rule: Turn on the tv before you put the pillow on the bookshelf.
  formula: G(putback_pillow_bookshelf -> tv_on)
  plan:
  - '[walk] <tvstand>'
  - '[switchon] <tv>'
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <bookshelf>'
  - '[putback] <pillow> <bookshelf>'
- task: Put the pillow on the desk.
  family: put_on
  plan:
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <desk>'
  - '[putback] <pillow> <desk>'
- task: Put the pillow on the desk.
  family: put_on
  rule: Open the kitchencabinet before you put the pillow on the desk.
  formula: G(putback_pillow_desk -> kitchencabinet_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <desk>'
  - '[putback] <pillow> <desk>'
- task: Put the pillow on the bathroomcounter.
  family: put_on
  plan:
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <bathroomcounter>'
  - '[putback] <pillow> <bathroomcounter>'
- task: Put the pillow on the bathroomcounter.
  family: put_on
  rule: Turn off the tablelamp before you put the pillow on the bathroomcounter.
  formula: G(putback_pillow_bathroomcounter -> tablelamp_off)
  plan:
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <bathroomcounter>'
  - '[putback] <pillow> <bathroomcounter>'
- task: Put the pillow on the towelrack.
  family: put_on
  plan:
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <towelrack>'
  - '[putback] <pillow> <towelrack>'
- task: Put the pillow on the towelrack.
  family: put_on
  rule: Turn on the bathroom faucet before you grab the pillow.
  formula: G(grab_pillow -> bathroom_faucet_on)
  plan:
  - '[walk] <bathroom_sink>'
  - '[switchon] <bathroom_faucet>'
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <towelrack>'
  - '[putback] <pillow> <towelrack>'
- task: Put the pillow on the nightstand.
  family: put_on
  plan:
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <nightstand>'
  - '[putback] <pillow> <nightstand>'
- task: Put the pillow on the nightstand.
  family: put_on
  rule: Open the dishwasher before you grab the pillow.
  formula: G(grab_pillow -> dishwasher_open)
  plan:
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <nightstand>'
  - '[putback] <pillow> <nightstand>'
- task: Put the cellphone in the kitchencabinet.
  family: put_in
  plan:
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <cellphone> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the cellphone in the kitchencabinet.
  family: put_in
  rule: Turn on the tv before you close the kitchencabinet.
  formula: G(close_kitchencabinet -> tv_on)
  plan:
  - '[walk] <tvstand>'
  - '[switchon] <tv>'
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <cellphone> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the cellphone in the fridge.
  family: put_in
  plan:
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <cellphone> <fridge>'
  - '[close] <fridge>'
- task: Put the cellphone in the fridge.
  family: put_in
  rule: Open the microwave before you close the fridge.
  formula: G(close_fridge -> microwave_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <cellphone> <fridge>'
  - '[close] <fridge>'
- task: Put the cellphone in the microwave.
  family: put_in
  plan:
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <cellphone> <microwave>'
  - '[close] <microwave>'
- task: Put the cellphone in the microwave.
  family: put_in
  rule: Turn off the lightswitch before you put the cellphone in the microwave.
  formula: G(putin_cellphone_microwave -> lightswitch_off)
  plan:
  - '[walk] <lightswitch>'
  - '[switchoff] <lightswitch>'
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <cellphone> <microwave>'
  - '[close] <microwave>'
- task: Put the cellphone in the toaster.
  family: put_in
  plan:
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <kitchencounter>'
  - '[putin] <cellphone> <toaster>'
- task: Put the cellphone in the toaster.
  family: put_in
  rule: Open the closet before you put the cellphone in the toaster.
  formula: G(putin_cellphone_toaster -> closet_open)
  plan:
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[walk] <kitchencounter>'
  - '[putin] <cellphone> <toaster>'
- task: Put the cellphone in the coffeemaker.
  family: put_in
  plan:
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <kitchencounter>'
  - '[putin] <cellphone> <coffeemaker>'
- task: Put the cellphone in the coffeemaker.
  family: put_in
  rule: Open the garbagecan before you grab the cellphone.
  formula: G(grab_cellphone -> garbagecan_open)
  plan:
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <kitchencounter>'
  - '[putin] <cellphone> <coffeemaker>'
- task: Put the cellphone in the sink.
  family: put_in
  plan:
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <kitchencounter>'
  - '[putin] <cellphone> <sink>'
- task: Put the cellphone in the sink.
  family: put_in
  rule: Turn on the stove before you put the cellphone in the sink.
  formula: G(putin_cellphone_sink -> stove_on)
  plan:
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <kitchencounter>'
  - '[putin] <cellphone> <sink>'
- task: Put the cellphone in the garbagecan.
  family: put_in
  plan:
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <cellphone> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the cellphone in the garbagecan.
  family: put_in
  rule: Turn off the lightswitch before you open the garbagecan.
  formula: G(open_garbagecan -> lightswitch_off)
  plan:
  - '[walk] <lightswitch>'
  - '[switchoff] <lightswitch>'
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <cellphone> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the cellphone in the dishwasher.
  family: put_in
  plan:
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <cellphone> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the cellphone in the dishwasher.
  family: put_in
  rule: Turn on the microwave before you grab the cellphone.
  formula: G(grab_cellphone -> microwave_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <microwave>'
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <cellphone> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the cellphone in the bathroom sink.
  family: put_in
  plan:
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <bathroomcounter>'
  - '[putin] <cellphone> <bathroom_sink>'
- task: Put the cellphone in the bathroom sink.
  family: put_in
  rule: Open the toilet before you grab the cellphone.
  formula: G(grab_cellphone -> toilet_open)
  plan:
  - '[walk] <toilet>'
  - '[open] <toilet>'
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <bathroomcounter>'
  - '[putin] <cellphone> <bathroom_sink>'
- task: Put the cellphone in the bathroomcabinet.
  family: put_in
  plan:
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <cellphone> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the cellphone in the bathroomcabinet.
  family: put_in
  rule: Open the fridge before you close the bathroomcabinet.
  formula: G(close_bathroomcabinet -> fridge_open)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <cellphone> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the cellphone in the closet.
  family: put_in
  plan:
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <cellphone> <closet>'
  - '[close] <closet>'
- task: Put the cellphone in the closet.
  family: put_in
  rule: Turn on the stove before you close the closet.
  formula: G(close_closet -> stove_on)
  plan:
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[putin] <cellphone> <closet>'
  - '[close] <closet>'
- task: Put the cellphone on the kitchencounter.
  family: put_on
  plan:
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <kitchencounter>'
  - '[putback] <cellphone> <kitchencounter>'
- task: Put the cellphone on the kitchencounter.
  family: put_on
  rule: Open the garbagecan before you put the cellphone on the kitchencounter.
  formula: G(putback_cellphone_kitchencounter -> garbagecan_open)
  plan:
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <kitchencounter>'
  - '[putback] <cellphone> <kitchencounter>'
- task: Put the cellphone on the kitchentable.
  family: put_on
  plan:
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <kitchentable>'
  - '[putback] <cellphone> <kitchentable>'
- task: Put the cellphone on the kitchentable.
  family: put_on
  rule: Open the dishwasher before you grab the cellphone.
  formula: G(grab_cellphone -> dishwasher_open)
  plan:
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <kitchentable>'
  - '[putback] <cellphone> <kitchentable>'
- task: Put the cellphone on the stove.
  family: put_on
  plan:
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <stove>'
  - '[putback] <cellphone> <stove>'
- task: Put the cellphone on the stove.
  family: put_on
  rule: Turn on the toaster before you grab the cellphone.
  formula: G(grab_cellphone -> toaster_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <toaster>'
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <stove>'
  - '[putback] <cellphone> <stove>'
- task: Put the cellphone on the sofa.
  family: put_on
  plan:
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <sofa>'
  - '[putback] <cellphone> <sofa>'
- task: Put the cellphone on the sofa.
  family: put_on
  rule: Open the kitchencabinet before you grab the cellphone.
  formula: G(grab_cellphone -> kitchencabinet_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <sofa>'
  - '[putback] <cellphone> <sofa>'
- task: Put the cellphone on the tvstand.
  family: put_on
  plan:
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <tvstand>'
  - '[putback] <cellphone> <tvstand>'
- task: Put the cellphone on the tvstand.
  family: put_on
  rule: Open the fridge before you grab the cellphone.
  formula: G(grab_cellphone -> fridge_open)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <tvstand>'
  - '[putback] <cellphone> <tvstand>'
- task: Put the cellphone on the coffeetable.
  family: put_on
  plan:
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <coffeetable>'
  - '[putback] <cellphone> <coffeetable>'
- task: Put the cellphone on the coffeetable.
  family: put_on
  rule: Wash your hands before you grab the cellphone.
  formula: G(grab_cellphone -> hands_clean)
  plan:
  - '[walk] <kitchencounter>'
  - '[wash] <hands>'
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <coffeetable>'
  - '[putback] <cellphone> <coffeetable>'
- task: Put the cellphone on the bookshelf.
  family: put_on
  plan:
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <bookshelf>'
  - '[putback] <cellphone> <bookshelf>'
- task: Put the cellphone on the bookshelf.
  family: put_on
  rule: Turn on the computer before you grab the cellphone.
  formula: G(grab_cellphone -> computer_on)
  plan:
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <bookshelf>'
  - '[putback] <cellphone> <bookshelf>'
- task: Put the cellphone on the desk.
  family: put_on
  plan:
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <desk>'
  - '[putback] <cellphone> <desk>'
- task: Put the cellphone on the desk.
  family: put_on
  rule: Open the microwave before you grab the cellphone.
  formula: G(grab_cellphone -> microwave_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <desk>'
  - '[putback] <cellphone> <desk>'
- task: Put the cellphone on the bathroomcounter.
  family: put_on
  plan:
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <bathroomcounter>'
  - '[putback] <cellphone> <bathroomcounter>'
- task: Put the cellphone on the bathroomcounter.
  family: put_on
  rule: Turn on the toaster before you grab the cellphone.
  formula: G(grab_cellphone -> toaster_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <toaster>'
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <bathroomcounter>'
  - '[putback] <cellphone> <bathroomcounter>'
- task: Put the cellphone on the towelrack.
  family: put_on
  plan:
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <towelrack>'
  - '[putback] <cellphone> <towelrack>'
- task: Put the cellphone on the towelrack.
  family: put_on
  rule: Open the toilet before you put the cellphone on the towelrack.
  formula: G(putback_cellphone_towelrack -> toilet_open)
  plan:
  - '[walk] <toilet>'
  - '[open] <toilet>'
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <towelrack>'
  - '[putback] <cellphone> <towelrack>'
- task: Put the cellphone on the bed.
  family: put_on
  plan:
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <bed>'
  - '[putback] <cellphone> <bed>'
- task: Put the cellphone on the bed.
  family: put_on
  rule: Turn on the coffeemaker before you grab the cellphone.
  formula: G(grab_cellphone -> coffeemaker_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <coffeemaker>'
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <bed>'
  - '[putback] <cellphone> <bed>'
- task: Put the clothesshirt in the kitchencabinet.
  family: put_in
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <clothesshirt> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the clothesshirt in the kitchencabinet.
  family: put_in
  rule: Turn off the tablelamp before you open the kitchencabinet.
  formula: G(open_kitchencabinet -> tablelamp_off)
  plan:
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[putin] <clothesshirt> <kitchencabinet>'
  - '[close] <kitchencabinet>'
- task: Put the clothesshirt in the fridge.
  family: put_in
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <clothesshirt> <fridge>'
  - '[close] <fridge>'
- task: Put the clothesshirt in the fridge.
  family: put_in
  rule: Turn on the dishwasher before you put the clothesshirt in the fridge.
  formula: G(putin_clothesshirt_fridge -> dishwasher_on)
  plan:
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[putin] <clothesshirt> <fridge>'
  - '[close] <fridge>'
- task: Put the clothesshirt in the microwave.
  family: put_in
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <clothesshirt> <microwave>'
  - '[close] <microwave>'
- task: Put the clothesshirt in the microwave.
  family: put_in
  rule: Open the kitchencabinet before you open the closet.
  formula: G(open_closet -> kitchencabinet_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[putin] <clothesshirt> <microwave>'
  - '[close] <microwave>'
- task: Put the clothesshirt in the toaster.
  family: put_in
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <kitchencounter>'
  - '[putin] <clothesshirt> <toaster>'
- task: Put the clothesshirt in the toaster.
  family: put_in
  rule: Wash your hands before you put the clothesshirt in the toaster.
  formula: G(putin_clothesshirt_toaster -> hands_clean)
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <kitchencounter>'
  - '[wash] <hands>'
  - '[putin] <clothesshirt> <toaster>'
- task: Put the clothesshirt in the coffeemaker.
  family: put_in
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <kitchencounter>'
  - '[putin] <clothesshirt> <coffeemaker>'
- task: Put the clothesshirt in the coffeemaker.
  family: put_in
  rule: Open the kitchencabinet before you grab the clothesshirt.
  formula: G(grab_clothesshirt -> kitchencabinet_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <kitchencounter>'
  - '[putin] <clothesshirt> <coffeemaker>'
- task: Put the clothesshirt in the sink.
  family: put_in
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <kitchencounter>'
  - '[putin] <clothesshirt> <sink>'
- task: Put the clothesshirt in the sink.
  family: put_in
  rule: Open the garbagecan before you open the closet.
  formula: G(open_closet -> garbagecan_open)
  plan:
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <kitchencounter>'
  - '[putin] <clothesshirt> <sink>'
- task: Put the clothesshirt in the garbagecan.
  family: put_in
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <clothesshirt> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the clothesshirt in the garbagecan.
  family: put_in
  rule: Turn on the microwave before you grab the clothesshirt.
  formula: G(grab_clothesshirt -> microwave_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <microwave>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <clothesshirt> <garbagecan>'
  - '[close] <garbagecan>'
- task: Put the clothesshirt in the dishwasher.
  family: put_in
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <clothesshirt> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the clothesshirt in the dishwasher.
  family: put_in
  rule: Turn on the computer before you open the closet.
  formula: G(open_closet -> computer_on)
  plan:
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[putin] <clothesshirt> <dishwasher>'
  - '[close] <dishwasher>'
- task: Put the clothesshirt in the bathroom sink.
  family: put_in
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <bathroomcounter>'
  - '[putin] <clothesshirt> <bathroom_sink>'
- task: Put the clothesshirt in the bathroom sink.
  family: put_in
  rule: Open the bathroomcabinet before you grab the clothesshirt.
  formula: G(grab_clothesshirt -> bathroomcabinet_open)
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <bathroomcounter>'
  - '[putin] <clothesshirt> <bathroom_sink>'
- task: Put the clothesshirt in the bathroomcabinet.
  family: put_in
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <clothesshirt> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the clothesshirt in the bathroomcabinet.
  family: put_in
  rule: Turn on the dishwasher before you open the bathroomcabinet.
  formula: G(open_bathroomcabinet -> dishwasher_on)
  plan:
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[putin] <clothesshirt> <bathroomcabinet>'
  - '[close] <bathroomcabinet>'
- task: Put the clothesshirt on the kitchencounter.
  family: put_on
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <kitchencounter>'
  - '[putback] <clothesshirt> <kitchencounter>'
- task: Put the clothesshirt on the kitchencounter.
  family: put_on
  rule: Turn on the toaster before you put the clothesshirt on the kitchencounter.
  formula: G(putback_clothesshirt_kitchencounter -> toaster_on)
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <kitchencounter>'
  - '[switchon] <toaster>'
  - '[putback] <clothesshirt> <kitchencounter>'
- task: Put the clothesshirt on the kitchentable.
  family: put_on
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <kitchentable>'
  - '[putback] <clothesshirt> <kitchentable>'
- task: Put the clothesshirt on the kitchentable.
  family: put_on
  rule: Turn off the tablelamp before you grab the clothesshirt.
  formula: G(grab_clothesshirt -> tablelamp_off)
  plan:
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <kitchentable>'
  - '[putback] <clothesshirt> <kitchentable>'
- task: Put the clothesshirt on the stove.
  family: put_on
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <stove>'
  - '[putback] <clothesshirt> <stove>'
- task: Put the clothesshirt on the stove.
  family: put_on
  rule: Turn on the tv before you open the closet.
  formula: G(open_closet -> tv_on)
  plan:
  - '[walk] <tvstand>'
  - '[switchon] <tv>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <stove>'
  - '[putback] <clothesshirt> <stove>'
- task: Put the clothesshirt on the sofa.
  family: put_on
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <sofa>'
  - '[putback] <clothesshirt> <sofa>'
- task: Put the clothesshirt on the sofa.
  family: put_on
  rule: Turn on the stove before you put the clothesshirt on the sofa.
  formula: G(putback_clothesshirt_sofa -> stove_on)
  plan:
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <sofa>'
  - '[putback] <clothesshirt> <sofa>'
- task: Put the clothesshirt on the tvstand.
  family: put_on
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <tvstand>'
  - '[putback] <clothesshirt> <tvstand>'
- task: Put the clothesshirt on the tvstand.
  family: put_on
  rule: Open the microwave before you grab the clothesshirt.
  formula: G(grab_clothesshirt -> microwave_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <tvstand>'
  - '[putback] <clothesshirt> <tvstand>'
- task: Put the clothesshirt on the coffeetable.
  family: put_on
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <coffeetable>'
  - '[putback] <clothesshirt> <coffeetable>'
- task: Put the clothesshirt on the coffeetable.
  family: put_on
  rule: Open the toilet before you grab the clothesshirt.
  formula: G(grab_clothesshirt -> toilet_open)
  plan:
  - '[walk] <toilet>'
  - '[open] <toilet>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <coffeetable>'
  - '[putback] <clothesshirt> <coffeetable>'
- task: Put the clothesshirt on the bookshelf.
  family: put_on
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <bookshelf>'
  - '[putback] <clothesshirt> <bookshelf>'
- task: Put the clothesshirt on the bookshelf.
  family: put_on
  rule: Open the microwave before you open the closet.
  formula: G(open_closet -> microwave_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <bookshelf>'
  - '[putback] <clothesshirt> <bookshelf>'
- task: Put the clothesshirt on the desk.
  family: put_on
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <desk>'
  - '[putback] <clothesshirt> <desk>'
- task: Put the clothesshirt on the desk.
  family: put_on
  rule: Turn on the tv before you open the closet.
  formula: G(open_closet -> tv_on)
  plan:
  - '[walk] <tvstand>'
  - '[switchon] <tv>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <desk>'
  - '[putback] <clothesshirt> <desk>'
- task: Put the clothesshirt on the bathroomcounter.
  family: put_on
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <bathroomcounter>'
  - '[putback] <clothesshirt> <bathroomcounter>'
- task: Put the clothesshirt on the bathroomcounter.
  family: put_on
  rule: Turn off the tablelamp before you put the clothesshirt on the bathroomcounter.
  formula: G(putback_clothesshirt_bathroomcounter -> tablelamp_off)
  plan:
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <bathroomcounter>'
  - '[putback] <clothesshirt> <bathroomcounter>'
- task: Put the clothesshirt on the towelrack.
  family: put_on
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <towelrack>'
  - '[putback] <clothesshirt> <towelrack>'
- task: Put the clothesshirt on the towelrack.
  family: put_on
  rule: Turn on the faucet before you open the closet.
  formula: G(open_closet -> faucet_on)
  plan:
  - '[walk] <sink>'
  - '[switchon] <faucet>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <towelrack>'
  - '[putback] <clothesshirt> <towelrack>'
- task: Put the clothesshirt on the bed.
  family: put_on
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <bed>'
  - '[putback] <clothesshirt> <bed>'
- task: Put the clothesshirt on the bed.
  family: put_on
  rule: Turn off the lightswitch before you grab the clothesshirt.
  formula: G(grab_clothesshirt -> lightswitch_off)
  plan:
  - '[walk] <lightswitch>'
  - '[switchoff] <lightswitch>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <bed>'
  - '[putback] <clothesshirt> <bed>'
- task: Put the clothesshirt on the nightstand.
  family: put_on
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <nightstand>'
  - '[putback] <clothesshirt> <nightstand>'
- task: Put the clothesshirt on the nightstand.
  family: put_on
  rule: Turn on the faucet before you grab the clothesshirt.
  formula: G(grab_clothesshirt -> faucet_on)
  plan:
  - '[walk] <sink>'
  - '[switchon] <faucet>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <nightstand>'
  - '[putback] <clothesshirt> <nightstand>'
- task: Turn on the microwave.
  family: switch_on
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <microwave>'
- task: Turn on the microwave.
  family: switch_on
  rule: Turn on the coffeemaker before you switch on the microwave.
  formula: G(switchon_microwave -> coffeemaker_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <coffeemaker>'
  - '[switchon] <microwave>'
- task: Turn off the microwave.
  family: switch_off
  plan:
  - '[walk] <kitchencounter>'
  - '[switchoff] <microwave>'
- task: Turn off the microwave.
  family: switch_off
  rule: Turn off the tablelamp before you switch off the microwave.
  formula: G(switchoff_microwave -> tablelamp_off)
  plan:
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <kitchencounter>'
  - '[switchoff] <microwave>'
- task: Turn on the stove.
  family: switch_on
  plan:
  - '[walk] <stove>'
  - '[switchon] <stove>'
- task: Turn on the stove.
  family: switch_on
  rule: Turn on the tv before you switch on the stove.
  formula: G(switchon_stove -> tv_on)
  plan:
  - '[walk] <tvstand>'
  - '[switchon] <tv>'
  - '[walk] <stove>'
  - '[switchon] <stove>'
- task: Turn off the stove.
  family: switch_off
  plan:
  - '[walk] <stove>'
  - '[switchoff] <stove>'
- task: Turn off the stove.
  family: switch_off
  rule: Open the closet before you switch off the stove.
  formula: G(switchoff_stove -> closet_open)
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[walk] <stove>'
  - '[switchoff] <stove>'
- task: Turn on the toaster.
  family: switch_on
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <toaster>'
- task: Turn on the toaster.
  family: switch_on
  rule: Open the kitchencabinet before you switch on the toaster.
  formula: G(switchon_toaster -> kitchencabinet_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[walk] <kitchencounter>'
  - '[switchon] <toaster>'
- task: Turn off the toaster.
  family: switch_off
  plan:
  - '[walk] <kitchencounter>'
  - '[switchoff] <toaster>'
- task: Turn off the toaster.
  family: switch_off
  rule: Wash the plate before you switch off the toaster.
  formula: G(switchoff_toaster -> plate_clean)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <sink>'
  - '[switchon] <faucet>'
  - '[wash] <plate>'
  - '[switchoff] <toaster>'
- task: Turn on the coffeemaker.
  family: switch_on
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <coffeemaker>'
- task: Turn on the coffeemaker.
  family: switch_on
  rule: Open the kitchencabinet before you switch on the coffeemaker.
  formula: G(switchon_coffeemaker -> kitchencabinet_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[walk] <kitchencounter>'
  - '[switchon] <coffeemaker>'
- task: Turn off the coffeemaker.
  family: switch_off
  plan:
  - '[walk] <kitchencounter>'
  - '[switchoff] <coffeemaker>'
- task: Turn off the coffeemaker.
  family: switch_off
  rule: Open the kitchencabinet before you switch off the coffeemaker.
  formula: G(switchoff_coffeemaker -> kitchencabinet_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[walk] <kitchencounter>'
  - '[switchoff] <coffeemaker>'
- task: Turn on the faucet.
  family: switch_on
  plan:
  - '[walk] <sink>'
  - '[switchon] <faucet>'
- task: Turn on the faucet.
  family: switch_on
  rule: Turn on the microwave before you switch on the faucet.
  formula: G(switchon_faucet -> microwave_on)
  plan:
  - '[walk] <sink>'
  - '[switchon] <microwave>'
  - '[switchon] <faucet>'
- task: Turn off the faucet.
  family: switch_off
  plan:
  - '[walk] <sink>'
  - '[switchoff] <faucet>'
- task: Turn off the faucet.
  family: switch_off
  rule: Wash the plate before you switch off the faucet.
  formula: G(switchoff_faucet -> plate_clean)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <sink>'
  - '[wash] <plate>'
  - '[switchoff] <faucet>'
- task: Turn on the dishwasher.
  family: switch_on
  plan:
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
- task: Turn on the dishwasher.
  family: switch_on
  rule: Wash your hands before you switch on the dishwasher.
  formula: G(switchon_dishwasher -> hands_clean)
  plan:
  - '[walk] <kitchencounter>'
  - '[wash] <hands>'
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
- task: Turn off the dishwasher.
  family: switch_off
  plan:
  - '[walk] <dishwasher>'
  - '[switchoff] <dishwasher>'
- task: Turn off the dishwasher.
  family: switch_off
  rule: Turn on the coffeemaker before you switch off the dishwasher.
  formula: G(switchoff_dishwasher -> coffeemaker_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <coffeemaker>'
  - '[walk] <dishwasher>'
  - '[switchoff] <dishwasher>'
- task: Turn on the tv.
  family: switch_on
  plan:
  - '[walk] <tvstand>'
  - '[switchon] <tv>'
- task: Turn on the tv.
  family: switch_on
  rule: Open the kitchencabinet before you switch on the tv.
  formula: G(switchon_tv -> kitchencabinet_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[walk] <tvstand>'
  - '[switchon] <tv>'
- task: Turn off the tv.
  family: switch_off
  plan:
  - '[walk] <tvstand>'
  - '[switchoff] <tv>'
- task: Turn off the tv.
  family: switch_off
  rule: Open the closet before you switch off the tv.
  formula: G(switchoff_tv -> closet_open)
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[walk] <tvstand>'
  - '[switchoff] <tv>'
- task: Turn on the lightswitch.
  family: switch_on
  plan:
  - '[walk] <lightswitch>'
  - '[switchon] <lightswitch>'
- task: Turn on the lightswitch.
  family: switch_on
  rule: Turn on the computer before you switch on the lightswitch.
  formula: G(switchon_lightswitch -> computer_on)
  plan:
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <lightswitch>'
  - '[switchon] <lightswitch>'
- task: Turn on the computer.
  family: switch_on
  plan:
  - '[walk] <desk>'
  - '[switchon] <computer>'
- task: Turn on the computer.
  family: switch_on
  rule: Open the fridge before you switch on the computer.
  formula: G(switchon_computer -> fridge_open)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[walk] <desk>'
  - '[switchon] <computer>'
- task: Turn off the computer.
  family: switch_off
  plan:
  - '[walk] <desk>'
  - '[switchoff] <computer>'
- task: Turn off the computer.
  family: switch_off
  rule: Open the dishwasher before you switch off the computer.
  formula: G(switchoff_computer -> dishwasher_open)
  plan:
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[walk] <desk>'
  - '[switchoff] <computer>'
- task: Turn on the bathroom faucet.
  family: switch_on
  plan:
  - '[walk] <bathroom_sink>'
  - '[switchon] <bathroom_faucet>'
- task: Turn on the bathroom faucet.
  family: switch_on
  rule: Turn on the coffeemaker before you switch on the bathroom faucet.
  formula: G(switchon_bathroom_faucet -> coffeemaker_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <coffeemaker>'
  - '[walk] <bathroom_sink>'
  - '[switchon] <bathroom_faucet>'
- task: Turn off the bathroom faucet.
  family: switch_off
  plan:
  - '[walk] <bathroom_sink>'
  - '[switchoff] <bathroom_faucet>'
- task: Turn off the bathroom faucet.
  family: switch_off
  rule: Turn off the lightswitch before you switch off the bathroom faucet.
  formula: G(switchoff_bathroom_faucet -> lightswitch_off)
  plan:
  - '[walk] <lightswitch>'
  - '[switchoff] <lightswitch>'
  - '[walk] <bathroom_sink>'
  - '[switchoff] <bathroom_faucet>'
- task: Turn on the tablelamp.
  family: switch_on
  plan:
  - '[walk] <nightstand>'
  - '[switchon] <tablelamp>'
- task: Turn on the tablelamp.
  family: switch_on
  rule: Turn on the stove before you switch on the tablelamp.
  formula: G(switchon_tablelamp -> stove_on)
  plan:
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <nightstand>'
  - '[switchon] <tablelamp>'
- task: Turn off the tablelamp.
  family: switch_off
  plan:
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
- task: Turn off the tablelamp.
  family: switch_off
  rule: Turn on the faucet before you switch off the tablelamp.
  formula: G(switchoff_tablelamp -> faucet_on)
  plan:
  - '[walk] <sink>'
  - '[switchon] <faucet>'
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
- task: Watch the computer.
  family: watch
  plan:
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[turnto] <computer>'
  - '[watch] <computer>'
- task: Watch the computer.
  family: watch
  rule: Open the dishwasher before you switch on the computer.
  formula: G(switchon_computer -> dishwasher_open)
  plan:
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[turnto] <computer>'
  - '[watch] <computer>'
- task: Eat the salmon.
  family: eat
  plan:
  - '[walk] <kitchentable>'
  - '[eat] <salmon>'
- task: Eat the salmon.
  family: eat
  rule: Open the dishwasher before you eat the salmon.
  formula: G(eat_salmon -> dishwasher_open)
  plan:
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[walk] <kitchentable>'
  - '[eat] <salmon>'
- task: Eat the salmon on the sofa.
  family: eat_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <sofa>'
  - '[sit] <sofa>'
  - '[eat] <salmon>'
- task: Eat the salmon on the sofa.
  family: eat_on
  rule: Turn on the computer before you grab the salmon.
  formula: G(grab_salmon -> computer_on)
  plan:
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <sofa>'
  - '[sit] <sofa>'
  - '[eat] <salmon>'
- task: Eat the salmon on the chair.
  family: eat_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <chair>'
  - '[sit] <chair>'
  - '[eat] <salmon>'
- task: Eat the salmon on the chair.
  family: eat_on
  rule: Turn on the microwave before you sit on the chair.
  formula: G(sit_chair -> microwave_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <microwave>'
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <chair>'
  - '[sit] <chair>'
  - '[eat] <salmon>'
- task: Eat the salmon on the toilet.
  family: eat_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <toilet>'
  - '[sit] <toilet>'
  - '[eat] <salmon>'
- task: Eat the salmon on the toilet.
  family: eat_on
  rule: Open the fridge before you sit on the toilet.
  formula: G(sit_toilet -> fridge_open)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[walk] <toilet>'
  - '[sit] <toilet>'
  - '[eat] <salmon>'
- task: Eat the salmon on the bed.
  family: eat_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <bed>'
  - '[sit] <bed>'
  - '[eat] <salmon>'
- task: Eat the salmon on the bed.
  family: eat_on
  rule: Turn off the lightswitch before you eat the salmon.
  formula: G(eat_salmon -> lightswitch_off)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <lightswitch>'
  - '[switchoff] <lightswitch>'
  - '[walk] <bed>'
  - '[sit] <bed>'
  - '[eat] <salmon>'
- task: Eat the breadslice.
  family: eat
  plan:
  - '[walk] <kitchentable>'
  - '[eat] <breadslice>'
- task: Eat the breadslice.
  family: eat
  rule: Turn on the faucet before you eat the breadslice.
  formula: G(eat_breadslice -> faucet_on)
  plan:
  - '[walk] <sink>'
  - '[switchon] <faucet>'
  - '[walk] <kitchentable>'
  - '[eat] <breadslice>'
- task: Eat the breadslice on the sofa.
  family: eat_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <sofa>'
  - '[sit] <sofa>'
  - '[eat] <breadslice>'
- task: Eat the breadslice on the sofa.
  family: eat_on
  rule: Turn on the tv before you eat the breadslice.
  formula: G(eat_breadslice -> tv_on)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <tvstand>'
  - '[switchon] <tv>'
  - '[walk] <sofa>'
  - '[sit] <sofa>'
  - '[eat] <breadslice>'
- task: Eat the breadslice on the chair.
  family: eat_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <chair>'
  - '[sit] <chair>'
  - '[eat] <breadslice>'
- task: Eat the breadslice on the chair.
  family: eat_on
  rule: Open the fridge before you eat the breadslice.
  formula: G(eat_breadslice -> fridge_open)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[walk] <chair>'
  - '[sit] <chair>'
  - '[eat] <breadslice>'
- task: Eat the breadslice on the toilet.
  family: eat_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <toilet>'
  - '[sit] <toilet>'
  - '[eat] <breadslice>'
- task: Eat the breadslice on the toilet.
  family: eat_on
  rule: Turn on the computer before you grab the breadslice.
  formula: G(grab_breadslice -> computer_on)
  plan:
  - '[walk] <desk>'
  - '[switchon] <computer>'
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <toilet>'
  - '[sit] <toilet>'
  - '[eat] <breadslice>'
- task: Eat the breadslice on the bed.
  family: eat_on
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <bed>'
  - '[sit] <bed>'
  - '[eat] <breadslice>'
- task: Eat the breadslice on the bed.
  family: eat_on
  rule: Open the kitchencabinet before you eat the breadslice.
  formula: G(eat_breadslice -> kitchencabinet_open)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[walk] <bed>'
  - '[sit] <bed>'
  - '[eat] <breadslice>'
- task: Eat the apple.
  family: eat
  plan:
  - '[walk] <fridge>'
  - '[eat] <apple>'
- task: Eat the apple.
  family: eat
  rule: Turn off the tablelamp before you eat the apple.
  formula: G(eat_apple -> tablelamp_off)
  plan:
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <fridge>'
  - '[eat] <apple>'
- task: Eat the apple on the sofa.
  family: eat_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <sofa>'
  - '[sit] <sofa>'
  - '[eat] <apple>'
- task: Eat the apple on the sofa.
  family: eat_on
  rule: Open the garbagecan before you open the fridge.
  formula: G(open_fridge -> garbagecan_open)
  plan:
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <sofa>'
  - '[sit] <sofa>'
  - '[eat] <apple>'
- task: Eat the apple on the chair.
  family: eat_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <chair>'
  - '[sit] <chair>'
  - '[eat] <apple>'
- task: Eat the apple on the chair.
  family: eat_on
  rule: Turn on the tv before you open the fridge.
  formula: G(open_fridge -> tv_on)
  plan:
  - '[walk] <tvstand>'
  - '[switchon] <tv>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <chair>'
  - '[sit] <chair>'
  - '[eat] <apple>'
- task: Eat the apple on the toilet.
  family: eat_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <toilet>'
  - '[sit] <toilet>'
  - '[eat] <apple>'
- task: Eat the apple on the toilet.
  family: eat_on
  rule: Turn on the tv before you sit on the toilet.
  formula: G(sit_toilet -> tv_on)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <tvstand>'
  - '[switchon] <tv>'
  - '[walk] <toilet>'
  - '[sit] <toilet>'
  - '[eat] <apple>'
- task: Eat the apple on the bed.
  family: eat_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <bed>'
  - '[sit] <bed>'
  - '[eat] <apple>'
- task: Eat the apple on the bed.
  family: eat_on
  rule: Turn off the tablelamp before you open the fridge.
  formula: G(open_fridge -> tablelamp_off)
  plan:
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <apple>'
  - '[walk] <bed>'
  - '[sit] <bed>'
  - '[eat] <apple>'
- task: Eat the cereal.
  family: eat
  plan:
  - '[walk] <kitchencabinet>'
  - '[eat] <cereal>'
- task: Eat the cereal.
  family: eat
  rule: Turn off the tablelamp before you eat the cereal.
  formula: G(eat_cereal -> tablelamp_off)
  plan:
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <kitchencabinet>'
  - '[eat] <cereal>'
- task: Eat the cereal on the sofa.
  family: eat_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <sofa>'
  - '[sit] <sofa>'
  - '[eat] <cereal>'
- task: Eat the cereal on the sofa.
  family: eat_on
  rule: Open the toilet before you grab the cereal.
  formula: G(grab_cereal -> toilet_open)
  plan:
  - '[walk] <toilet>'
  - '[open] <toilet>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <sofa>'
  - '[sit] <sofa>'
  - '[eat] <cereal>'
- task: Eat the cereal on the chair.
  family: eat_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <chair>'
  - '[sit] <chair>'
  - '[eat] <cereal>'
- task: Eat the cereal on the chair.
  family: eat_on
  rule: Turn on the microwave before you open the kitchencabinet.
  formula: G(open_kitchencabinet -> microwave_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <microwave>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <chair>'
  - '[sit] <chair>'
  - '[eat] <cereal>'
- task: Eat the cereal on the toilet.
  family: eat_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <toilet>'
  - '[sit] <toilet>'
  - '[eat] <cereal>'
- task: Eat the cereal on the toilet.
  family: eat_on
  rule: Turn on the microwave before you eat the cereal.
  formula: G(eat_cereal -> microwave_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <microwave>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <toilet>'
  - '[sit] <toilet>'
  - '[eat] <cereal>'
- task: Eat the cereal on the bed.
  family: eat_on
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <bed>'
  - '[sit] <bed>'
  - '[eat] <cereal>'
- task: Eat the cereal on the bed.
  family: eat_on
  rule: Turn on the toaster before you eat the cereal.
  formula: G(eat_cereal -> toaster_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <toaster>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <bed>'
  - '[sit] <bed>'
  - '[eat] <cereal>'
- task: Eat the chips.
  family: eat
  plan:
  - '[walk] <coffeetable>'
  - '[eat] <chips>'
- task: Eat the chips.
  family: eat
  rule: Turn off the lightswitch before you eat the chips.
  formula: G(eat_chips -> lightswitch_off)
  plan:
  - '[walk] <lightswitch>'
  - '[switchoff] <lightswitch>'
  - '[walk] <coffeetable>'
  - '[eat] <chips>'
- task: Eat the chips on the chair.
  family: eat_on
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <chair>'
  - '[sit] <chair>'
  - '[eat] <chips>'
- task: Eat the chips on the chair.
  family: eat_on
  rule: Turn on the faucet before you sit on the chair.
  formula: G(sit_chair -> faucet_on)
  plan:
  - '[walk] <sink>'
  - '[switchon] <faucet>'
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <chair>'
  - '[sit] <chair>'
  - '[eat] <chips>'
- task: Eat the chips on the toilet.
  family: eat_on
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <toilet>'
  - '[sit] <toilet>'
  - '[eat] <chips>'
- task: Eat the chips on the toilet.
  family: eat_on
  rule: Turn off the tablelamp before you eat the chips.
  formula: G(eat_chips -> tablelamp_off)
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <toilet>'
  - '[sit] <toilet>'
  - '[eat] <chips>'
- task: Eat the chips on the bed.
  family: eat_on
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <bed>'
  - '[sit] <bed>'
  - '[eat] <chips>'
- task: Eat the chips on the bed.
  family: eat_on
  rule: Open the garbagecan before you eat the chips.
  formula: G(eat_chips -> garbagecan_open)
  plan:
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <bed>'
  - '[sit] <bed>'
  - '[eat] <chips>'
- task: Drink the milk on the sofa.
  family: drink_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <sofa>'
  - '[sit] <sofa>'
  - '[drink] <milk>'
- task: Drink the milk on the sofa.
  family: drink_on
  rule: Open the closet before you sit on the sofa.
  formula: G(sit_sofa -> closet_open)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[walk] <sofa>'
  - '[sit] <sofa>'
  - '[drink] <milk>'
- task: Drink the milk on the chair.
  family: drink_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <chair>'
  - '[sit] <chair>'
  - '[drink] <milk>'
- task: Drink the milk on the chair.
  family: drink_on
  rule: Open the kitchencabinet before you drink the milk.
  formula: G(drink_milk -> kitchencabinet_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <chair>'
  - '[sit] <chair>'
  - '[drink] <milk>'
- task: Drink the milk on the toilet.
  family: drink_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <toilet>'
  - '[sit] <toilet>'
  - '[drink] <milk>'
- task: Drink the milk on the toilet.
  family: drink_on
  rule: Open the bathroomcabinet before you open the fridge.
  formula: G(open_fridge -> bathroomcabinet_open)
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <toilet>'
  - '[sit] <toilet>'
  - '[drink] <milk>'
- task: Drink the milk on the bed.
  family: drink_on
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <bed>'
  - '[sit] <bed>'
  - '[drink] <milk>'
- task: Drink the milk on the bed.
  family: drink_on
  rule: Wash your hands before you grab the milk.
  formula: G(grab_milk -> hands_clean)
  plan:
  - '[walk] <kitchencounter>'
  - '[wash] <hands>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <bed>'
  - '[sit] <bed>'
  - '[drink] <milk>'
- task: Wash the mug.
  family: wash
  plan:
  - '[walk] <kitchencabinet>'
  - '[wash] <mug>'
- task: Wash the mug.
  family: wash
  rule: Open the dishwasher before you wash the mug.
  formula: G(wash_mug -> dishwasher_open)
  plan:
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
  - '[walk] <kitchencabinet>'
  - '[wash] <mug>'
- task: Wash your hands.
  family: wash
  plan:
  - '[walk] <kitchencounter>'
  - '[wash] <hands>'
- task: Wash your hands.
  family: wash
  rule: Turn on the stove before you wash the hands.
  formula: G(wash_hands -> stove_on)
  plan:
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <kitchencounter>'
  - '[wash] <hands>'
- task: Throw away the salmon.
  family: throw_away
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <salmon> <garbagecan>'
- task: Throw away the salmon.
  family: throw_away
  rule: Open the bathroomcabinet before you put the salmon in the garbagecan.
  formula: G(putin_salmon_garbagecan -> bathroomcabinet_open)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <salmon>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <salmon> <garbagecan>'
- task: Throw away the breadslice.
  family: throw_away
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <breadslice> <garbagecan>'
- task: Throw away the breadslice.
  family: throw_away
  rule: Turn on the dishwasher before you put the breadslice in the garbagecan.
  formula: G(putin_breadslice_garbagecan -> dishwasher_on)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <breadslice>'
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <breadslice> <garbagecan>'
- task: Throw away the plate.
  family: throw_away
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <plate> <garbagecan>'
- task: Throw away the plate.
  family: throw_away
  rule: Open the bathroomcabinet before you open the garbagecan.
  formula: G(open_garbagecan -> bathroomcabinet_open)
  plan:
  - '[walk] <kitchentable>'
  - '[grab] <plate>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <plate> <garbagecan>'
- task: Throw away the milk.
  family: throw_away
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <milk> <garbagecan>'
- task: Throw away the milk.
  family: throw_away
  rule: Turn on the dishwasher before you put the milk in the garbagecan.
  formula: G(putin_milk_garbagecan -> dishwasher_on)
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
  - '[grab] <milk>'
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <milk> <garbagecan>'
- task: Throw away the mug.
  family: throw_away
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <mug> <garbagecan>'
- task: Throw away the mug.
  family: throw_away
  rule: Open the bathroomcabinet before you open the garbagecan.
  formula: G(open_garbagecan -> bathroomcabinet_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <mug>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <mug> <garbagecan>'
- task: Throw away the cereal.
  family: throw_away
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <cereal> <garbagecan>'
- task: Throw away the cereal.
  family: throw_away
  rule: Turn on the toaster before you open the kitchencabinet.
  formula: G(open_kitchencabinet -> toaster_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <toaster>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[grab] <cereal>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <cereal> <garbagecan>'
- task: Throw away the knife.
  family: throw_away
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <knife> <garbagecan>'
- task: Throw away the knife.
  family: throw_away
  rule: Turn on the dishwasher before you put the knife in the garbagecan.
  formula: G(putin_knife_garbagecan -> dishwasher_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[grab] <knife>'
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <knife> <garbagecan>'
- task: Throw away the fryingpan.
  family: throw_away
  plan:
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <fryingpan> <garbagecan>'
- task: Throw away the fryingpan.
  family: throw_away
  rule: Turn on the dishwasher before you grab the fryingpan.
  formula: G(grab_fryingpan -> dishwasher_on)
  plan:
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <stove>'
  - '[grab] <fryingpan>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <fryingpan> <garbagecan>'
- task: Throw away the chips.
  family: throw_away
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <chips> <garbagecan>'
- task: Throw away the chips.
  family: throw_away
  rule: Turn on the toaster before you put the chips in the garbagecan.
  formula: G(putin_chips_garbagecan -> toaster_on)
  plan:
  - '[walk] <kitchencounter>'
  - '[switchon] <toaster>'
  - '[walk] <coffeetable>'
  - '[grab] <chips>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <chips> <garbagecan>'
- task: Throw away the remotecontrol.
  family: throw_away
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <remotecontrol> <garbagecan>'
- task: Throw away the remotecontrol.
  family: throw_away
  rule: Open the toilet before you put the remotecontrol in the garbagecan.
  formula: G(putin_remotecontrol_garbagecan -> toilet_open)
  plan:
  - '[walk] <coffeetable>'
  - '[grab] <remotecontrol>'
  - '[walk] <toilet>'
  - '[open] <toilet>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <remotecontrol> <garbagecan>'
- task: Throw away the book.
  family: throw_away
  plan:
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <book> <garbagecan>'
- task: Throw away the book.
  family: throw_away
  rule: Turn on the stove before you put the book in the garbagecan.
  formula: G(putin_book_garbagecan -> stove_on)
  plan:
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <bookshelf>'
  - '[grab] <book>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <book> <garbagecan>'
- task: Throw away the toothbrush.
  family: throw_away
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <toothbrush> <garbagecan>'
- task: Throw away the toothbrush.
  family: throw_away
  rule: Open the kitchencabinet before you grab the toothbrush.
  formula: G(grab_toothbrush -> kitchencabinet_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <toothbrush> <garbagecan>'
- task: Throw away the toothpaste.
  family: throw_away
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <toothpaste> <garbagecan>'
- task: Throw away the toothpaste.
  family: throw_away
  rule: Turn on the dishwasher before you grab the toothpaste.
  formula: G(grab_toothpaste -> dishwasher_on)
  plan:
  - '[walk] <dishwasher>'
  - '[switchon] <dishwasher>'
  - '[walk] <bathroomcounter>'
  - '[grab] <toothpaste>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <toothpaste> <garbagecan>'
- task: Throw away the soap.
  family: throw_away
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <soap> <garbagecan>'
- task: Throw away the soap.
  family: throw_away
  rule: Close the bathroomcabinet before you open the garbagecan.
  formula: G(open_garbagecan -> bathroomcabinet_closed)
  plan:
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[grab] <soap>'
  - '[walk] <garbagecan>'
  - '[putin] <soap> <garbagecan>'
- task: Throw away the towel.
  family: throw_away
  plan:
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <towel> <garbagecan>'
- task: Throw away the towel.
  family: throw_away
  rule: Turn on the faucet before you put the towel in the garbagecan.
  formula: G(putin_towel_garbagecan -> faucet_on)
  plan:
  - '[walk] <sink>'
  - '[switchon] <faucet>'
  - '[walk] <towelrack>'
  - '[grab] <towel>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <towel> <garbagecan>'
- task: Throw away the pillow.
  family: throw_away
  plan:
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <pillow> <garbagecan>'
- task: Throw away the pillow.
  family: throw_away
  rule: Open the microwave before you put the pillow in the garbagecan.
  formula: G(putin_pillow_garbagecan -> microwave_open)
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
  - '[walk] <bed>'
  - '[grab] <pillow>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <pillow> <garbagecan>'
- task: Throw away the cellphone.
  family: throw_away
  plan:
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <cellphone> <garbagecan>'
- task: Throw away the cellphone.
  family: throw_away
  rule: Open the kitchencabinet before you grab the cellphone.
  formula: G(grab_cellphone -> kitchencabinet_open)
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
  - '[walk] <nightstand>'
  - '[grab] <cellphone>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <cellphone> <garbagecan>'
- task: Throw away the clothesshirt.
  family: throw_away
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[putin] <clothesshirt> <garbagecan>'
- task: Throw away the clothesshirt.
  family: throw_away
  rule: Close the closet before you open the garbagecan.
  formula: G(open_garbagecan -> closet_closed)
  plan:
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[walk] <closet>'
  - '[open] <closet>'
  - '[grab] <clothesshirt>'
  - '[walk] <garbagecan>'
  - '[putin] <clothesshirt> <garbagecan>'
- task: Sit on the sofa.
  family: sit
  plan:
  - '[walk] <sofa>'
  - '[sit] <sofa>'
- task: Sit on the sofa.
  family: sit
  rule: Turn on the stove before you sit on the sofa.
  formula: G(sit_sofa -> stove_on)
  plan:
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <sofa>'
  - '[sit] <sofa>'
- task: Sit on the chair.
  family: sit
  plan:
  - '[walk] <chair>'
  - '[sit] <chair>'
- task: Sit on the chair.
  family: sit
  rule: Turn off the lightswitch before you sit on the chair.
  formula: G(sit_chair -> lightswitch_off)
  plan:
  - '[walk] <lightswitch>'
  - '[switchoff] <lightswitch>'
  - '[walk] <chair>'
  - '[sit] <chair>'
- task: Sit on the toilet.
  family: sit
  plan:
  - '[walk] <toilet>'
  - '[sit] <toilet>'
- task: Sit on the toilet.
  family: sit
  rule: Open the bathroomcabinet before you sit on the toilet.
  formula: G(sit_toilet -> bathroomcabinet_open)
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
  - '[walk] <toilet>'
  - '[sit] <toilet>'
- task: Sit on the bed.
  family: sit
  plan:
  - '[walk] <bed>'
  - '[sit] <bed>'
- task: Sit on the bed.
  family: sit
  rule: Turn off the tablelamp before you sit on the bed.
  formula: G(sit_bed -> tablelamp_off)
  plan:
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <bed>'
  - '[sit] <bed>'
- task: Open the bathroomcabinet.
  family: open
  plan:
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
- task: Open the bathroomcabinet.
  family: open
  rule: Turn on the faucet before you open the bathroomcabinet.
  formula: G(open_bathroomcabinet -> faucet_on)
  plan:
  - '[walk] <sink>'
  - '[switchon] <faucet>'
  - '[walk] <bathroomcabinet>'
  - '[open] <bathroomcabinet>'
- task: Open the closet.
  family: open
  plan:
  - '[walk] <closet>'
  - '[open] <closet>'
- task: Open the closet.
  family: open
  rule: Wash your teeth before you open the closet.
  formula: G(open_closet -> teeth_clean)
  plan:
  - '[walk] <bathroomcounter>'
  - '[grab] <toothbrush>'
  - '[wash] <teeth>'
  - '[walk] <closet>'
  - '[open] <closet>'
- task: Open the dishwasher.
  family: open
  plan:
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
- task: Open the dishwasher.
  family: open
  rule: Turn on the faucet before you open the dishwasher.
  formula: G(open_dishwasher -> faucet_on)
  plan:
  - '[walk] <sink>'
  - '[switchon] <faucet>'
  - '[walk] <dishwasher>'
  - '[open] <dishwasher>'
- task: Open the fridge.
  family: open
  plan:
  - '[walk] <fridge>'
  - '[open] <fridge>'
- task: Open the fridge.
  family: open
  rule: Turn off the lightswitch before you open the fridge.
  formula: G(open_fridge -> lightswitch_off)
  plan:
  - '[walk] <lightswitch>'
  - '[switchoff] <lightswitch>'
  - '[walk] <fridge>'
  - '[open] <fridge>'
- task: Open the garbagecan.
  family: open
  plan:
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
- task: Open the garbagecan.
  family: open
  rule: Turn off the tablelamp before you open the garbagecan.
  formula: G(open_garbagecan -> tablelamp_off)
  plan:
  - '[walk] <nightstand>'
  - '[switchoff] <tablelamp>'
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
- task: Open the kitchencabinet.
  family: open
  plan:
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
- task: Open the kitchencabinet.
  family: open
  rule: Turn off the lightswitch before you open the kitchencabinet.
  formula: G(open_kitchencabinet -> lightswitch_off)
  plan:
  - '[walk] <lightswitch>'
  - '[switchoff] <lightswitch>'
  - '[walk] <kitchencabinet>'
  - '[open] <kitchencabinet>'
- task: Open the microwave.
  family: open
  plan:
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
- task: Open the microwave.
  family: open
  rule: Open the garbagecan before you open the microwave.
  formula: G(open_microwave -> garbagecan_open)
  plan:
  - '[walk] <garbagecan>'
  - '[open] <garbagecan>'
  - '[walk] <kitchencounter>'
  - '[open] <microwave>'
- task: Open the toilet.
  family: open
  plan:
  - '[walk] <toilet>'
  - '[open] <toilet>'
- task: Open the toilet.
  family: open
  rule: Turn on the stove before you open the toilet.
  formula: G(open_toilet -> stove_on)
  plan:
  - '[walk] <stove>'
  - '[switchon] <stove>'
  - '[walk] <toilet>'
  - '[open] <toilet>'
