# malformed PDDL: one line naming the domain file, line and column
command: [graph, domain.pddl, problem.pddl]
error: PDDLError
message: "PDDL syntax error in the domain"
file: domain.pddl
line: 5
