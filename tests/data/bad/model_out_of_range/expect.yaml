# a probability of 1.3: the file, line and column, and the key
command: [check, sf3, --model, probs.yaml]
error: ModelError
message: "actions.go_maintain_machine.effects.machine_is_maintained: expected a probability in [0, 1], found 1.3"
file: probs.yaml
line: 5
