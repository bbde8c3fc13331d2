; expect: UnsupportedFeatureError naming "numeric change (increase)", this file, line 11
(define (domain fuel)
(:requirements :strips :fluents :durative-actions)
(:predicates (at_a) (at_b))
(:functions (fuel))
(:durative-action drive
 :parameters ()
 :duration (= ?duration 2)
 :condition (at start (at_a))
 :effect (and (at end (at_b)) (at start (not (at_a)))
   (at end (increase (fuel) 1))))
)
