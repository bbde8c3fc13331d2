# the original text format with an unknown predicate
command: [check, sf3, --model, probs.txt]
error: ModelError
message: "unknown fact (machine_is_broken m1)"
file: probs.txt
line: 3
