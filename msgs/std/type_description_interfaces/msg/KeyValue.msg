# Represents an arbitrary key-value pair for application-specific information.

string key
string value
