# bakebot_executive: plan assembly, execution against the bridge, the human-help fallback.
bakebot_executive:
  ros__parameters:
    bag_dir: bags                   # result/status bag_path = <bag_dir>/<recipe_id> (same as bakebot_recorder)
    queue_limit: 3                  # recipes waiting behind the running one; more are refused (action goals
                                    # go first and may displace the newest queued /recipe/parsed recipe)
    inferencer: "bakebot_executive.inference:PlanInferencer.load_default"
    plan_weights: ""                # "" = the packaged data/plan_weights.json
    journal_path: auto              # accepted recipes + finished steps, fsynced; a restarted executive resumes
                                    # from it (auto = <bag_dir>/../log/bakebot_executive/journal.jsonl, "" = off)
    diagnostics_period_s: 1.0       # s between /diagnostics messages (received/done/refused/dropped, queue)
    # execution / replanning
    max_attempts: 3                 # bridge tries per baking primitive before asking a person
    precondition_policy: help       # unmet STRIPS precondition: help | run | fail
    grasp_orientations: ["12", "3", "6", "9"]   # bowl grasps, next one tried after a failed pour
    retry_radius_scale: 0.8         # 1: mixing radius factor per retry (another approach)
    robot_primitives: [pour, mix, scrape, preheat, bake, cut, slice, dice, halve, quarter, julienne,
                       grease, place, sprinkle, drain, cool, refrigerate, wait]
    human_on_akg_none: true         # actions of verbs the AKG does not know -> ask a person
    mise_en_place_consistency: true # send consistency_<ingredient> (from the AKG) with mise_en_place
    # faults: never hang
    unavailable_wait_s: 60.0        # s a recipe pauses (status "paused") for a missing bridge/reasoner/parser
    availability_poll_s: 0.5        # s between checks while paused
    server_wait_s: 2.0              # s to wait for a server before calling it unavailable
    service_timeout_s: 5.0          # s for /akg/resolve_action and /pr2/world_state answers
    parse_timeout_s: 30.0           # s for a /recipe/parse answer
    primitive_timeout_s: 600.0      # s for one /pr2/run_primitive result
    bridge_heartbeat_topic: /joint_states   # the bridge publishes it at >= 50 Hz
    bridge_liveness_timeout_s: 3.0  # s of heartbeat silence -> bridge lost mid-primitive
    cancel_timeout_s: 1.5           # s to wait for the bridge to confirm a cancel (at most twice: a stop fits 5 s)
    # human help
    help_timeout_s: 120.0           # s to wait for /bakebot/help_response (0 = forever)
    help_default: skip              # applied on timeout: done | skip | abort
    speech_mode: auto               # auto | play | wav | off (auto: play with an audio device, else WAV)
    speech_wav_dir: log/speech          # WAV files in wav mode
    speech_voice: en
    speech_speed_wpm: 160           # words per minute
    # parameter defaults when neither the recipe nor the AKG give one
    default_pouring_angle_max_rad: 1.5      # rad, inside the bridge's (0, pi/2]
    default_pouring_duration_s: 3.0
    default_mix_motion: circular
    default_mix_radius_fraction_max: 0.7    # 1 (fraction of the bowl radius; AKG stirring bound)
    default_mix_repetitions: 10
    default_cut_repetitions: 4
    default_cut_position: slicing_position
    default_cut_tool: knife
    default_bake_temperature_c: 180.0
    default_bake_duration_s: 900.0
    default_cool_duration_s: 60.0
    default_wait_duration_s: 60.0
