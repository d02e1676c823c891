# Represents a complete type description, including the type itself as well as the types it references.

# Description of the type.
IndividualTypeDescription type_description
# Descriptions of all referenced types, recursively.
IndividualTypeDescription[] referenced_type_descriptions
