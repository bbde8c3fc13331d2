; The ceiling's hand-solved problem (tests/test_optimal.py): one durative action whose
; over-all condition can fail while it runs.
(define (domain ceiling)
(:requirements :strips :durative-actions)
(:predicates (ready) (done))

(:durative-action work
 :parameters ()
 :duration (= ?duration 1)
 :condition (and (at start (ready)) (over all (ready)))
 :effect (at end (done)))
)
