# conditional effects are refused, naming the feature and the file
command: [plan, domain.pddl, problem.pddl]
error: UnsupportedFeatureError
message: "unsupported PDDL feature: conditional effects (when)"
file: domain.pddl
line: 9
