# a missing problem file: named, with "no such file"
command: [plan, ../../toy/domain.pddl, nowhere/problem.pddl]
error: PDDLError
message: "no such file"
file: nowhere/problem.pddl
