; A toy domain whose plan graphs are known by hand (tests/test_partial_order.py).
(define (domain toy)
(:requirements :strips :typing :negative-preconditions :durative-actions)
(:predicates (p) (q) (r) (s))

; establishes (p) at its end
(:durative-action add_p
 :parameters ()
 :duration (= ?duration 1)
 :condition (and)
 :effect (at end (p)))

; needs (p) throughout: an over-all condition
(:durative-action over_p
 :parameters ()
 :duration (= ?duration 1)
 :condition (over all (p))
 :effect (at end (s)))

; deletes (p) at its start: a threat to over_p, undoes add_p
(:durative-action del_p
 :parameters ()
 :duration (= ?duration 1)
 :condition (and)
 :effect (at start (not (p))))

; needs (r) at start, deletes it at end
(:durative-action del_r
 :parameters ()
 :duration (= ?duration 1)
 :condition (at start (r))
 :effect (at end (not (r))))

; needs (not (r)): a negative condition
(:durative-action needs_not_r
 :parameters ()
 :duration (= ?duration 1)
 :condition (at start (not (r)))
 :effect (at end (s)))

; a variable duration
(:durative-action slow
 :parameters ()
 :duration (and (>= ?duration 2) (<= ?duration 5))
 :condition (and)
 :effect (at end (q)))

; instantaneous: uses (p), makes (q)
(:action use_p
 :parameters ()
 :precondition (p)
 :effect (q))
)
