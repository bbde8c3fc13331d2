# the original text format with a malformed effect on line 4
command: [check, sf3, --model, probs.txt]
error: ModelError
message: "expected 'pred%P(effect)', found 'machine_is_maintained=0.85'"
file: probs.txt
line: 4
