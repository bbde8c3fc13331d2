# timed initial literals are refused (MODEL.md section 1), naming the problem file
command: [check, ../../toy/domain.pddl, problem.pddl]
error: UnsupportedFeatureError
message: "unsupported PDDL feature: timed initial literals"
file: problem.pddl
line: 5
