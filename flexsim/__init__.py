"""flexsim: human-instructed, dynamically reconfigurable autonomous driving on SUMO."""

__version__ = "0.1.0"
