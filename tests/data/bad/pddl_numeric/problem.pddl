(define (problem f1) (:domain fuel) (:init (at_a) (= (fuel) 0)) (:goal (at_b)))
