// The one length limit on what a page or a link hands to an element: every attribute and
// every embed.html parameter. The longest useful value (a quaternion with 17 digits per
// component, Euler angles with order and frame) is ~120 characters; the limit keeps the
// parsing of a hostile value (30,000 digits in a link) short whatever the parser.

/** The most characters an attribute or an embed.html parameter may have. */
export const MAX_ATTRIBUTE_LENGTH = 1000;

/**
 * The message for a value longer than {@link MAX_ATTRIBUTE_LENGTH} (naming its start, not
 * repeating all of it), or undefined when it is short enough.
 */
export function tooLong(name: string, value: string | null): string | undefined {
  if (value === null || value.length <= MAX_ATTRIBUTE_LENGTH) return undefined;
  return `${name}="${value.slice(0, 20)}…": too long (${value.length} characters; at most ${MAX_ATTRIBUTE_LENGTH})`;
}
