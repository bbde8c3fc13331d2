(define (problem c1) (:domain cond) (:init (p)) (:goal (q)))
