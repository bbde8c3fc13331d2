; expect: UnsupportedFeatureError naming "conditional effects (when)", this file, line 9
(define (domain cond)
(:requirements :strips :conditional-effects)
(:predicates (p) (q))
(:action a
 :parameters ()
 :precondition (and)
 :effect (and
   (when (p) (q))))
)
