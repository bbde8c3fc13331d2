; expect: PDDLError at this file, line 5: a syntax error (the predicate list is not closed, so the parser stops at the action)
(define (domain broken)
(:requirements :strips :typing)
(:predicates (p) (q)
(:action a
 :parameters ()
 :precondition (p)
 :effect (q))
)
