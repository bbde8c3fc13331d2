# an unknown field in a probability file: the file, the line and the key
command: [check, sf3, --model, probs.yaml]
error: ModelError
message: "unknown field 'succes'"
file: probs.yaml
line: 3
