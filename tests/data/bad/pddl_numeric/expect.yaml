# numeric change is refused, naming the feature and the file
command: [plan, domain.pddl, problem.pddl]
error: UnsupportedFeatureError
message: "unsupported PDDL feature: numeric change (increase)"
file: domain.pddl
line: 11
