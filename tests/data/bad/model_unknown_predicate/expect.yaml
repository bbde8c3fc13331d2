# an unknown predicate in a probability file: the file, line and key
command: [check, sf3, --model, probs.yaml]
error: ModelError
message: "unknown predicate 'robot_at'"
file: probs.yaml
line: 4
