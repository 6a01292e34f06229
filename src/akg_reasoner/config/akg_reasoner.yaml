# akg_reasoner: the Actionable Knowledge Graph and its verb-matching cascade.
# Services: /akg/resolve_action (bakebot_interfaces/srv/ResolveAction), /akg/query (QueryGraph).
akg_reasoner:
  ros__parameters:
    # cascade: direct -> prefix_trimmed -> synonym (WordNet) -> similarity (embedding) -> llm -> none
    prefixes: [post, pre, un, re]     # prefixes trimmed when the rest is a lexicon verb
    spell_check: true                 # a word that is no English verb -> the one lexicon verb one edit away ("stirr")
    wordnet_enabled: true             # WordNet for lemmas, spelling and morphology
    synonym_stage_enabled: false      # the WordNet synonym stage: 1 right of 3 on held-out fold 1, < 90% (akg-eval-precision --folds)
    wordnet_index_senses: 3           # senses of each lexicon verb indexed
    wordnet_query_senses: 3           # senses of an unknown verb looked at
    wordnet_hypernym_depth: 2         # hypernym levels walked
    wordnet_wup_threshold: 0.9        # 1: Wu-Palmer similarity needed for a WordNet match
    wordnet_max_hyponyms: 150         # hypernym matches skip hub senses with more troponyms (move, change...); 0 = off
    wordnet_relations: [synonym]      # of synonym, hypernym, wup: only relations >= 90% precise (akg-eval-precision)
    wordnet_lexnames: [verb.contact, verb.change, verb.consumption]   # physical-action senses only
    embedding_enabled: true
    embedding_backend: table          # table (committed MiniLM vectors, numpy only) | minilm (live, needs torch) | auto
    similarity_threshold: 0.8         # cosine; >= 90% precise with the margin on labelled_verbs.tsv (akg-eval)
    similarity_margin: 0.1            # cosine lead over the best verb of any other core
    llm_enabled: false                # optional OpenAI-compatible classifier for verbs still unplaced
    llm_base_url: ""                  # e.g. http://127.0.0.1:8000/v1
    llm_model: ""
    llm_api_key_env: AKG_LLM_API_KEY  # name of the environment variable holding the key (never the key)
    llm_timeout_s: 10.0               # s per LLM request
    llm_cache_path: ""                # Turtle file the LLM answers (with provenance) persist to; "" = memory
    # input bounds
    max_verb_chars: 64
    max_object_chars: 256
    max_context_chars: 2000
    # /akg/query bounds
    query_max_rows: 1000              # rows; a request may ask for fewer
    query_timeout_s: 2.0              # s; a request may ask for less
    cache_size: 4096                  # verbs whose placement is memoized
    executor_threads: 1               # 1 = single-threaded (lowest resolve latency); 2 = resolve and query in parallel
