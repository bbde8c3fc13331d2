; A two-level type hierarchy (truck - vehicle - object), the feature up-tamer does not support:
; tests of the default planner choice (tests/test_planning.py, tests/test_cli_foundation.py).
(define (domain hierarchy)
(:requirements :strips :typing :durative-actions)
(:types vehicle place - object
        truck - vehicle)
(:predicates (at ?v - vehicle ?p - place) (road ?a ?b - place))

(:durative-action drive
 :parameters (?t - truck ?a ?b - place)
 :duration (= ?duration 2)
 :condition (and (at start (at ?t ?a)) (over all (road ?a ?b)))
 :effect (and (at start (not (at ?t ?a))) (at end (at ?t ?b))))
)
