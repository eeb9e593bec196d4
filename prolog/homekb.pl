:- module(homekb, []).
/** <module> Loads the whole homekb reasoner

Load this file to get the store, the OWL reasoner, name resolution, the
thesis's knowledge methods, consistency checking, the robot's home
knowledge and the JSON API that Python uses.
*/

:- use_module(kb_store).
:- use_module(owl_rdf).
:- use_module(owl_reasoner).
:- use_module(kb_names).
:- use_module(kb_methods).
:- use_module(consistency).
:- use_module(home_knowledge).
:- use_module(homekb_api).
:- use_module(api_writer).
