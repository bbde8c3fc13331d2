; expect: UnsupportedFeatureError naming "disjunctive conditions (or)", this file, line 8
(define (domain disj)
(:requirements :strips :disjunctive-preconditions)
(:predicates (p) (q) (r))
(:action a
 :parameters ()
 :precondition
   (or (p) (q))
 :effect (r))
)
