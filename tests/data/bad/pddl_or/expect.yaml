# disjunctive conditions are refused, naming the feature and the file
command: [check, domain.pddl, problem.pddl]
error: UnsupportedFeatureError
message: "unsupported PDDL feature: disjunctive conditions (or)"
file: domain.pddl
line: 8
